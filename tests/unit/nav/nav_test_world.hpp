#pragma once
// A small world for the navigator's tests: a walled room as a static map, a holonomic robot that follows each
// command exactly for one control period, people given directly (the caller's own perception).
#include <optional>
#include <vector>

#include "emonav/costmap/cost_values.hpp"
#include "emonav/costmap/costmap2d.hpp"
#include "emonav/nav/social_navigator.hpp"

namespace nav_test {

namespace en = emonav;
using en::core::Pose2;
using en::core::Twist2;
using en::core::Vec2;

/// A room of width x height [m] at 0.05 m with 0.1 m walls, origin at (0, 0).
inline en::costmap::Costmap2D room(double width, double height) {
    const double res = 0.05;
    en::costmap::Costmap2D map(static_cast<unsigned>(width / res), static_cast<unsigned>(height / res), res,
                               Vec2(0.0, 0.0));
    for (unsigned y = 0; y < map.size_y(); ++y)
        for (unsigned x = 0; x < map.size_x(); ++x)
            if (x < 2 || y < 2 || x + 2 >= map.size_x() || y + 2 >= map.size_y())
                map.set_cost(x, y, en::costmap::cost::lethal);
    return map;
}

/// Fills the world rectangle [lo, hi] with lethal cells.
inline void wall(en::costmap::Costmap2D& map, const Vec2& lo, const Vec2& hi) {
    const en::costmap::CellWindow w = map.window_of(lo, hi);
    for (int y = w.min_y; y < w.max_y; ++y)
        for (int x = w.min_x; x < w.max_x; ++x)
            map.set_cost(static_cast<unsigned>(x), static_cast<unsigned>(y), en::costmap::cost::lethal);
}

/// A person standing at `at` with `emotion`, id `id`.
inline en::proxemics::Person person(int id, const Vec2& at, en::proxemics::Emotion emotion,
                                    const Vec2& velocity = Vec2::Zero()) {
    en::proxemics::Person p;
    p.id = id;
    p.position = at;
    p.velocity = velocity;
    p.emotion = emotion;
    return p;
}

/// What a closed-loop run saw.
struct Run {
    bool reached = false;
    int ticks = 0;
    std::vector<Pose2> poses;
    std::vector<en::nav::NavStatus> statuses;
    double least_distance = 1e9;  ///< robot centre to the nearest person [m]
};

/// Drives `nav` from `start` for at most `max_ticks` 0.1 s ticks; people walk at constant velocity.
inline Run drive(en::nav::SocialNavigator& nav, Pose2 start, std::vector<en::proxemics::Person> people, int max_ticks) {
    Run run;
    Pose2 pose = start;
    Twist2 v;
    for (int k = 0; k < max_ticks; ++k) {
        en::nav::NavigatorInput in;
        in.time = 0.1 * k;
        in.robot_pose = pose;
        in.velocity = v;
        in.sensor_pose = pose;
        in.people = &people;
        const auto& out = nav.tick(in);
        run.poses.push_back(pose);
        run.statuses.push_back(out.status);
        run.ticks = k + 1;
        for (const auto& p : people)
            run.least_distance = std::min(run.least_distance, (p.position - pose.position).norm());
        if (out.status == en::nav::NavStatus::goal_reached) {
            run.reached = true;
            break;
        }
        v = out.cmd;
        pose = en::core::integrate(pose, v, 0.1);
        for (auto& p : people) p.position += 0.1 * p.velocity;
    }
    return run;
}

}  // namespace nav_test
