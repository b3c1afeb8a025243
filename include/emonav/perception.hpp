#pragma once
/// \file
/// Umbrella header of emonav::perception: scan segmentation, leg features, random forest, leg detector,
/// people tracker, labelled-scan I/O and evaluation.
#include "emonav/perception/default_model.hpp"
#include "emonav/perception/leg_dataset.hpp"
#include "emonav/perception/leg_detector.hpp"
#include "emonav/perception/leg_features.hpp"
#include "emonav/perception/people_tracker.hpp"
#include "emonav/perception/random_forest.hpp"
#include "emonav/perception/scan_csv.hpp"
#include "emonav/perception/segmentation.hpp"
