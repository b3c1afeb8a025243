// The navigation loop on a robot, without the simulator: a room as a costmap, one angry person whom the
// robot's own perception reports (here: a fixed list), and the SocialNavigator driving a robot whose motion
// is integrated from the commands. Prints what the navigator does and exits 1 if the goal is not reached
// or the person's zone is entered.
// Built and run by ctest (label 'example'); docs/navigation.md explains the loop.
#include <emonav/nav.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main() {
    namespace en = emonav;
    // An 8 m x 5 m room at 5 cm with walls around it (a map_server map would do the same).
    en::costmap::Costmap2D room(160, 100, 0.05, en::core::Vec2(0.0, 0.0));
    for (unsigned x = 0; x < room.size_x(); ++x)
        for (unsigned y = 0; y < room.size_y(); ++y)
            if (x < 2 || y < 2 || x + 2 >= room.size_x() || y + 2 >= room.size_y())
                room.set_cost(x, y, en::costmap::cost::lethal);

    en::nav::NavigatorParams params;  // Pepper and the paper's defaults (docs/navigation.md)
    en::nav::SocialNavigator navigator(room, params, std::nullopt);  // no leg detector: people come from us

    // An angry person the robot knows, standing 0.4 m beside the straight line: 1.5 m zone.
    std::vector<en::proxemics::Person> people(1);
    people[0].id = 1;
    people[0].position = en::core::Vec2(4.0, 2.9);
    people[0].emotion = en::proxemics::Emotion::angry;
    const double zone = en::proxemics::ProxemicsPolicy(params.proxemics).radius(en::proxemics::Emotion::angry);

    en::core::Pose2 pose(1.0, 2.5, 0.0);
    en::core::Twist2 velocity;
    navigator.set_goal(en::core::Pose2(7.0, 2.5, 0.0));
    const double dt = params.dwa.control_period;
    double nearest = INFINITY;
    en::nav::NavStatus status = en::nav::NavStatus::idle;
    for (int k = 0; k < 600 && status != en::nav::NavStatus::goal_reached; ++k) {
        en::nav::NavigatorInput in;
        in.time = k * dt;
        in.robot_pose = pose;
        in.velocity = velocity;
        in.people = &people;  // the caller's perception; no scan in this example
        const en::nav::NavigatorOutput& out = navigator.tick(in);
        if (out.status != status || k % 20 == 0)
            std::printf("t=%5.1f s  (%.2f, %.2f)  %-12s  cmd (%.2f, %.2f, %.2f)\n", in.time, pose.x(), pose.y(),
                        std::string(en::nav::to_string(out.status)).c_str(), out.cmd.vx, out.cmd.vy, out.cmd.wz);
        status = out.status;
        // The robot: the command, integrated (a real base would follow it with its own limits).
        velocity = out.cmd;
        pose = en::core::integrate(pose, velocity, dt);
        nearest = std::min(nearest, (pose.position - people[0].position).norm());
    }
    const auto& stats = navigator.stats();
    std::printf("status %s; nearest %.2f m (zone %.2f m); %ld ticks, %ld replans, %ld safety cuts\n",
                std::string(en::nav::to_string(status)).c_str(), nearest, zone, stats.ticks, stats.replans,
                stats.safety_cuts);
    if (status != en::nav::NavStatus::goal_reached) return 1;
    if (nearest < zone) return 1;
    return 0;
}
