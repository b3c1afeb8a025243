// `emonav legs track`: leg detector + people tracker over a recording (scans CSV or ROS bag), one row per
// track per scan. `emonav legs mot`: CLEAR MOT scores of such tracks against annotated people.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bag_input.hpp"
#include "commands.hpp"
#include "emonav/core/error.hpp"
#include "emonav/perception/clear_mot.hpp"
#include "emonav/perception/default_model.hpp"
#include "emonav/perception/track_recording.hpp"

namespace emonav::cli {
namespace {

namespace ep = emonav::perception;

struct TrackOptions {
    std::string scans;
    std::string odom;
    std::string bag;
    std::string scan_topic;
    std::string odom_topic;
    std::string model;
    std::string out;
    std::optional<double> threshold;
};

// Exactly one recording: --scans, or --bag with --scan-topic; one odometry at most.
void check_inputs(const TrackOptions& o) {
    if (o.scans.empty() == o.bag.empty())
        throw Error(o.bag.empty() ? "legs track: give the recording with --scans F.csv or --bag B --scan-topic T"
                                  : "legs track: --scans and --bag are alternatives: give one");
    if (!o.bag.empty() && o.scan_topic.empty())
        throw Error("legs track --bag: needs --scan-topic (the LaserScan topic)");
    if (o.bag.empty() && !o.scan_topic.empty()) throw Error("legs track --scan-topic: needs --bag");
    if (o.bag.empty() && !o.odom_topic.empty()) throw Error("legs track --odom-topic: needs --bag");
    if (!o.odom.empty() && !o.odom_topic.empty())
        throw Error("legs track: --odom and --odom-topic are alternatives: give one");
}

void run_track(const TrackOptions& o) {
    check_inputs(o);
    const std::string model_path = o.model.empty() ? ep::default_leg_model_path() : o.model;
    ep::LegDetectorParams dp;
    dp.leg_threshold = o.threshold;
    ep::LegDetector detector(ep::RandomForest::load(model_path, ep::kLegFeatureCount), dp);
    ep::PeopleTrackerParams tp;
    tp.min_leg_probability = detector.threshold();
    ep::PeopleTracker tracker(tp);

    std::vector<ep::LabelledScan> scans;
    std::optional<ep::OdometryInterpolator> odometry;
    if (!o.bag.empty()) {
        BagRecording r = read_bag_recording(o.bag, o.scan_topic, o.odom_topic);
        scans = std::move(r.scans);
        if (!o.odom_topic.empty()) odometry.emplace(std::move(r.odometry), 0.2, o.bag + " " + o.odom_topic);
    } else {
        scans = ep::read_scans_csv(o.scans);
    }
    if (!o.odom.empty()) odometry.emplace(ep::read_odometry_csv(o.odom), 0.2, o.odom);
    ep::LabelledScanSource source(scans, odometry ? &*odometry : nullptr);
    ep::TrackingCsvWriter writer(ep::TrackingCsvWriter::Kind::tracks, o.out);
    const std::size_t n =
        ep::track_recording(source, detector, tracker, [&](const ep::TrackRow& row) { writer.write(row); });
    writer.flush();
    std::fprintf(stderr, "tracked %zu scans (threshold %.4f, model %s): %lld track rows written to %s\n", n,
                 detector.threshold(), model_path.c_str(), writer.rows(), o.out.c_str());
}

struct MotOptions {
    std::string tracks;
    std::string truth;
    ep::ClearMotParams params;
    bool json = false;
};

void run_mot(const MotOptions& o) {
    o.params.validate();
    const auto r = ep::evaluate_clear_mot(ep::read_tracks_csv(o.tracks), ep::read_truth_csv(o.truth), o.params);
    if (o.json) {
        nlohmann::json people = nlohmann::json::array();
        for (const auto& p : r.people)
            people.push_back({{"person_id", p.person_id},
                              {"frames", p.frames},
                              {"matched", p.matched},
                              {"fragmentations", p.fragmentations},
                              {"id_switches", p.id_switches},
                              {"track_ids", p.track_ids}});
        const nlohmann::json j = {{"frames", r.frames},
                                  {"truths", r.truths},
                                  {"matches", r.matches},
                                  {"misses", r.misses},
                                  {"false_positives", r.false_positives},
                                  {"id_switches", r.id_switches},
                                  {"fragmentations", r.fragmentations},
                                  {"mota", r.mota},
                                  {"motp", r.motp ? nlohmann::json(*r.motp) : nlohmann::json(nullptr)},
                                  {"match_distance", o.params.match_distance},
                                  {"truth_tracks", people}};
        std::cout << j.dump() << "\n";
        return;
    }
    std::printf(
        "frames=%zu truths=%zu matches=%zu misses=%zu false_positives=%zu id_switches=%zu fragmentations=%zu "
        "mota=%.4f motp=",
        r.frames, r.truths, r.matches, r.misses, r.false_positives, r.id_switches, r.fragmentations, r.mota);
    if (r.motp) std::printf("%.4f", *r.motp);
    else std::printf("none");
    std::printf(" match_distance=%.3f\n", o.params.match_distance);
    for (const auto& p : r.people) {
        std::printf("person %d frames=%zu matched=%zu fragmentations=%zu id_switches=%zu tracks=", p.person_id,
                    p.frames, p.matched, p.fragmentations, p.id_switches);
        for (std::size_t i = 0; i < p.track_ids.size(); ++i) std::printf("%s%d", i ? "," : "", p.track_ids[i]);
        std::printf("\n");
    }
}

}  // namespace

void add_legs_track_command(CLI::App& legs, int& exit_code) {
    auto o = std::make_shared<TrackOptions>();
    auto* cmd = legs.add_subcommand("track", "run the leg detector and people tracker over a recording");
    cmd->add_option("--scans", o->scans, "the recording: a scans CSV of one sensor, in time order (or --bag)");
    cmd->add_option("--odom", o->odom,
                    "odometry CSV (stamp,x,y,yaw: the scan frame in the odometry frame), to track in a frame that "
                    "does not move with the robot");
    cmd->add_option("--bag", o->bag, "the recording: a ROS 1 bag (instead of --scans; needs --scan-topic)");
    cmd->add_option("--scan-topic", o->scan_topic, "the bag's sensor_msgs/LaserScan topic");
    cmd->add_option("--odom-topic", o->odom_topic,
                    "the bag's nav_msgs/Odometry topic (optional; the scan frame is placed on it through /tf_static)");
    cmd->add_option("--model", o->model, "forest file (default: the shipped model, or $EMONAV_LEG_MODEL)");
    cmd->add_option("--threshold", o->threshold, "leg probability threshold (default: the model's calibrated one)");
    cmd->add_option("--out", o->out, "tracks CSV to write (stamp,track_id,x,y,vx,vy,confidence)")->required();
    cmd->callback([o, &exit_code]() {
        run_track(*o);
        exit_code = 0;
    });
}

void add_legs_mot_command(CLI::App& legs, int& exit_code) {
    auto o = std::make_shared<MotOptions>();
    auto* cmd = legs.add_subcommand("mot", "CLEAR MOT scores of tracks against annotated people");
    cmd->add_option("--tracks", o->tracks, "tracks CSV (stamp,track_id,x,y,vx,vy,confidence)")->required();
    cmd->add_option("--truth", o->truth, "annotated people CSV (stamp,person_id,x,y); only its stamps are scored")
        ->required();
    cmd->add_option("--match-distance", o->params.match_distance, "largest track-to-person distance of a match [m]")
        ->capture_default_str();
    cmd->add_option("--stamp-tolerance", o->params.stamp_tolerance,
                    "a truth stamp takes the tracks of the nearest track stamp within this [s]")
        ->capture_default_str();
    cmd->add_flag("--json", o->json, "print one JSON object");
    cmd->callback([o, &exit_code]() {
        run_mot(*o);
        exit_code = 0;
    });
}

}  // namespace emonav::cli
