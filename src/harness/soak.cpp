// The soak run over random scenarios.
#include "emonav_harness/soak.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <mutex>
#include <thread>

#include "emonav/core/detail/splitmix64.hpp"
#include "emonav/core/error.hpp"

namespace emonav::sim {

void SoakParams::validate() const {
    require(scenarios >= 1, "SoakParams", "scenarios", scenarios, "must be >= 1");
    require(jobs >= 1 && jobs <= 256, "SoakParams", "jobs", jobs, "must be in [1, 256]");
    generator.validate();
}

std::uint64_t soak_episode_seed(std::uint64_t seed, int k) {
    using core::detail::splitmix64_hash;
    return splitmix64_hash(splitmix64_hash(seed) ^ static_cast<std::uint64_t>(k)) >> 11;
}

std::size_t resident_set_bytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size_pages = 0, resident_pages = 0;
    if (!(statm >> size_pages >> resident_pages)) return 0;
    const long page = ::sysconf(_SC_PAGESIZE);
    return resident_pages * static_cast<std::size_t>(page > 0 ? page : 4096);
}

namespace {

int emotion_index(proxemics::Emotion e) {
    switch (e) {
        case proxemics::Emotion::happy: return 0;
        case proxemics::Emotion::angry: return 2;
        default: return 1;
    }
}

}  // namespace

SoakReport run_soak(const SoakParams& params, const RunnerParams& runner_params, const perception::RandomForest& forest,
                    const std::function<void(const SoakEpisode&)>& on_episode) {
    params.validate();
    const auto t0 = std::chrono::steady_clock::now();
    SoakReport report;
    report.episodes.resize(static_cast<std::size_t>(params.scenarios));
    std::vector<std::array<int, 3>> met(report.episodes.size()), intruded(report.episodes.size());

    std::atomic<int> next{0};
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&]() {
        try {
            Runner runner = runner_params.people_source == PeopleSource::detector ? Runner(runner_params, forest)
                                                                                  : Runner(runner_params);
            for (int k = next++; k < params.scenarios; k = next++) {
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    if (failure) return;
                }
                const std::uint64_t seed = soak_episode_seed(params.seed, k);
                SoakEpisode ep;
                ep.seed = seed;
                const Scenario sc = random_scenario(seed, params.generator);
                ep.people = static_cast<int>(sc.people.size());
                const auto e0 = std::chrono::steady_clock::now();
                RunResult r;
                try {
                    r = runner.run(sc);
                } catch (const Error& e) {
                    throw Error("soak: scenario seed " + std::to_string(seed) + ": " + e.what());
                }
                ep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count();
                ep.reached_goal = r.reached_goal;
                ep.sim_time_s = r.sim_time_s;
                ep.world_collisions = r.world_collisions;
                ep.robot_caused_contacts = r.contacts.robot_caused;
                ep.other_contacts = r.contacts.other;
                ep.people_collisions = r.metrics.collisions;
                ep.end = r.end;
                ep.feasible_without_people = r.feasible_without_people;
                ep.zone_shrink_steps = r.navigator.zone_shrink_steps;
                ep.psych_violation = r.metrics.psych_violation;
                std::array<int, 3> m{}, v{};
                for (const auto& p : r.metrics.people) {
                    const int i = emotion_index(p.emotion);
                    ++m[static_cast<std::size_t>(i)];
                    if (p.true_zone.entries > 0) ++v[static_cast<std::size_t>(i)];
                }
                r = RunResult();  // release the trajectory before measuring
                ep.rss_bytes = resident_set_bytes();
                std::lock_guard<std::mutex> lock(mutex);
                report.episodes[static_cast<std::size_t>(k)] = ep;
                met[static_cast<std::size_t>(k)] = m;
                intruded[static_cast<std::size_t>(k)] = v;
                if (on_episode) on_episode(ep);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!failure) failure = std::current_exception();
        }
    };
    if (params.jobs == 1) {
        worker();
    } else {
        std::vector<std::thread> threads;
        for (int j = 0; j < params.jobs; ++j) threads.emplace_back(worker);
        for (auto& t : threads) t.join();
    }
    if (failure) std::rethrow_exception(failure);

    for (std::size_t k = 0; k < report.episodes.size(); ++k) {
        const SoakEpisode& ep = report.episodes[k];
        if (ep.reached_goal) ++report.reached_goal;
        else ++report.time_limit;
        report.world_collisions += ep.world_collisions;
        report.robot_caused_contacts += ep.robot_caused_contacts;
        report.other_contacts += ep.other_contacts;
        report.people_collisions += ep.people_collisions;
        ++report.ends[static_cast<std::size_t>(ep.end)];
        if (ep.feasible_without_people) {
            ++report.feasible;
            if (ep.reached_goal) ++report.feasible_reached_goal;
        }
        if (ep.world_collisions + ep.people_collisions > 0) ++report.episodes_with_collision;
        if (ep.psych_violation) ++report.psych_violations;
        if (ep.wall_time_s > report.max_episode_wall_s) report.max_episode_wall_s = ep.wall_time_s;
        for (std::size_t i = 0; i < 3; ++i) {
            report.people_by_emotion[i] += met[k][i];
            report.zone_violations_by_emotion[i] += intruded[k][i];
        }
    }
    report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
}

}  // namespace emonav::sim
