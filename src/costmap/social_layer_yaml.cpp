#include "../proxemics/yaml_util.hpp"
#include "emonav/costmap/social_layer.hpp"

#include <cmath>
#include <string>

namespace emonav::costmap {
namespace yu = emonav::yaml_util;

namespace {

bool as_bool(const YAML::Node& node, std::string_view where, std::string_view key) {
    if (node.IsScalar()) {
        try {
            return node.as<bool>();
        } catch (const YAML::Exception&) {
        }
    }
    throw field_error(where, key, node.IsScalar() ? node.Scalar() : std::string("<not a scalar>"),
                      "expected true or false");
}

}  // namespace

SocialLayerParams social_layer_params_from_yaml(std::string_view yaml_text, std::string_view where) {
    const YAML::Node root = yu::parse(yaml_text, where);
    yu::require_map(root, where, "");
    yu::reject_unknown_keys(root,
                            {"amplitude", "cutoff", "covariance", "factor", "keep_time", "still_speed",
                             "use_personal_zone", "zone_cost", "overwrite_unknown"},
                            where, "");
    SocialLayerParams p;
    if (root.IsMap()) {
        yu::read_double(root, "amplitude", p.amplitude, where, "");
        yu::read_double(root, "cutoff", p.cutoff, where, "");
        yu::read_double(root, "covariance", p.covariance, where, "");
        yu::read_double(root, "factor", p.factor, where, "");
        yu::read_double(root, "keep_time", p.keep_time, where, "");
        yu::read_double(root, "still_speed", p.still_speed, where, "");
        if (const YAML::Node n = root["use_personal_zone"])
            p.use_personal_zone = as_bool(n, where, "use_personal_zone");
        if (const YAML::Node n = root["overwrite_unknown"])
            p.overwrite_unknown = as_bool(n, where, "overwrite_unknown");
        if (const YAML::Node n = root["zone_cost"]) {
            const double v = yu::as_double(n, where, "zone_cost");
            require(v == std::floor(v) && v >= 0.0 && v <= 255.0, where, "zone_cost", v, "expected an integer cost");
            p.zone_cost = static_cast<int>(v);
        }
    }
    try {
        p.validate();
    } catch (const Error& e) {
        throw Error(std::string(where) + ": " + e.what());
    }
    return p;
}

}  // namespace emonav::costmap
