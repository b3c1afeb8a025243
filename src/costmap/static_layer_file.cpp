// StaticLayer::from_file reads a map_server map: file I/O, compiled into emonav::io.
#include "emonav/costmap/map_io.hpp"
#include "emonav/costmap/static_layer.hpp"

namespace emonav::costmap {

StaticLayer StaticLayer::from_file(const std::string& yaml_path, const MapInterpretation& interpretation,
                                   const StaticLayerParams& params) {
    return StaticLayer(load_map(yaml_path, interpretation), params);
}

}  // namespace emonav::costmap
