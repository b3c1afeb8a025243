#pragma once
/// \file
/// Umbrella header of emonav::report (SVG figures, tables, the replay and index pages). Compiled: link
/// emonav::emonav.
#include "emonav/report/episode_index.hpp"
#include "emonav/report/figures.hpp"
#include "emonav/report/output_folder.hpp"
#include "emonav/report/palette.hpp"
#include "emonav/report/replay.hpp"
#include "emonav/report/summary_table.hpp"
#include "emonav/report/svg.hpp"
