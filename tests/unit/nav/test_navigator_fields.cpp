// The navigator's field table (nav/navigator_fields.hpp) and the text setter (core/field_table.hpp).
#include <catch2/catch.hpp>

#include <functional>
#include <set>
#include <string>
#include <variant>

#include "emonav/core/error.hpp"
#include "emonav/nav/navigator_fields.hpp"

namespace en = emonav;
using en::nav::NavigatorParams;

namespace {

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const en::Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("navigator fields: names are unique and each entry reaches its own field") {
    const auto& table = en::nav::navigator_fields();
    REQUIRE(table.size() > 60);
    std::set<std::string> names;
    for (const auto& spec : table) CHECK(names.insert(spec.name).second);
    const NavigatorParams defaults;
    for (const auto& spec : table) {
        INFO(spec.name);
        CHECK(!spec.description.empty());
        NavigatorParams p;
        const bool is_choice = std::holds_alternative<en::core::ChoiceField<NavigatorParams>>(spec.field);
        if (std::holds_alternative<bool& (*)(NavigatorParams&)>(spec.field)) {
            const std::string flipped = en::core::field_value_text(spec, p) == "true" ? "false" : "true";
            en::core::set_field_from_text(spec, p, flipped, "test", spec.name);
            CHECK(en::core::field_value_text(spec, p) == flipped);
        } else if (std::holds_alternative<int& (*)(NavigatorParams&)>(spec.field)) {
            en::core::set_field_from_text(spec, p, "17", "test", spec.name);
            CHECK(en::core::field_value_text(spec, p) == "17");
        } else if (!is_choice || spec.name == "footprint_radius") {
            en::core::set_field_from_text(spec, p, "0.123", "test", spec.name);
            CHECK(en::core::field_value_text(spec, p) == "0.123");
        } else {
            continue;  // word choices: below
        }
        // Every other entry still shows its default: no two entries share a member.
        for (const auto& other : table)
            if (&other != &spec) {
                INFO(other.name);
                CHECK(en::core::field_value_text(other, p) == en::core::field_value_text(other, defaults));
            }
    }
}

TEST_CASE("navigator fields: choices take their words, and bad text names the place and the field") {
    const auto& table = en::nav::navigator_fields();
    NavigatorParams p;
    en::core::set_field_from_text(*en::core::find_field(table, "local_controller"), p, "follower", "s.yaml", "x");
    CHECK(p.local_controller == en::nav::LocalController::follower);
    en::core::set_field_from_text(*en::core::find_field(table, "manners.keep_side"), p, "left", "s.yaml", "x");
    CHECK(p.manners.keep_side == en::nav::Side::left);
    CHECK(en::core::find_field(table, "dwa.bogus") == nullptr);

    const NavigatorParams before = p;
    const auto* speed = en::core::find_field(table, "dwa.max_vel_x");
    REQUIRE(speed);
    CHECK(message_of([&] { en::core::set_field_from_text(*speed, p, "fast", "s.yaml", "overrides.dwa.max_vel_x"); }) ==
          "s.yaml: overrides.dwa.max_vel_x = 'fast': must be a number");
    CHECK_THAT(message_of([&] { en::core::set_field_from_text(*speed, p, "0.4m", "s.yaml", "v"); }),
               Catch::Contains("must be a number"));
    CHECK_THAT(message_of([&] {
                   en::core::set_field_from_text(*en::core::find_field(table, "dwa.vx_samples"), p, "1.5", "f", "n");
               }),
               Catch::Contains("must be an integer"));
    CHECK_THAT(message_of([&] {
                   en::core::set_field_from_text(*en::core::find_field(table, "safety.enabled"), p, "yes", "f", "n");
               }),
               Catch::Contains("must be true or false"));
    CHECK_THAT(message_of([&] {
                   en::core::set_field_from_text(*en::core::find_field(table, "local_controller"), p, "teb", "f", "n");
               }),
               Catch::Contains("teb"));
    CHECK_THAT(message_of([&] {
                   en::core::set_field_from_text(*en::core::find_field(table, "footprint_radius"), p, "-1", "f", "n");
               }),
               Catch::Contains("radius"));
    // Nothing was changed by the failures.
    CHECK(p.dwa.max_vel_x == before.dwa.max_vel_x);
    CHECK(p.dwa.vx_samples == before.dwa.vx_samples);
    CHECK(p.local_controller == before.local_controller);
    CHECK(p.footprint.circumscribed_radius() == before.footprint.circumscribed_radius());
}
