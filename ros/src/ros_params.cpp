// Reading the parameter tables from the ROS parameter server (include/emonav_ros/ros_params.hpp).
#include "emonav_ros/ros_params.hpp"

#include <algorithm>
#include <set>

#include <ros/param.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "emonav/core/error.hpp"

namespace emonav_ros {

namespace {

std::string shown(XmlRpc::XmlRpcValue& v) {
    switch (v.getType()) {
        case XmlRpc::XmlRpcValue::TypeString: return "\"" + static_cast<std::string>(v) + "\"";
        case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(v));
        case XmlRpc::XmlRpcValue::TypeDouble: return std::to_string(static_cast<double>(v));
        case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(v) ? "true" : "false";
        default: return v.toXml();  // a list or dictionary
    }
}

emonav::Error wrong_type(const std::string& name, XmlRpc::XmlRpcValue& v, const char* expected) {
    return emonav::Error("ROS parameter ~" + name + " = " + shown(v) + ": expected " + expected);
}

double number(const std::string& name, XmlRpc::XmlRpcValue& v) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
    throw wrong_type(name, v, "a number");
}

template <class Params>
struct Setter {
    const std::string& name;
    XmlRpc::XmlRpcValue& v;
    Params& p;
    void operator()(double& (*f)(Params&)) const { f(p) = number(name, v); }
    void operator()(int& (*f)(Params&)) const {
        if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) throw wrong_type(name, v, "an integer");
        f(p) = static_cast<int>(v);
    }
    void operator()(bool& (*f)(Params&)) const {
        if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) throw wrong_type(name, v, "true or false");
        f(p) = static_cast<bool>(v);
    }
    void operator()(std::string& (*f)(Params&)) const {
        if (v.getType() != XmlRpc::XmlRpcValue::TypeString) throw wrong_type(name, v, "a string");
        f(p) = static_cast<std::string>(v);
    }
    void operator()(const ChoiceField<Params>& c) const {
        try {
            if (c.numeric) c.set(p, number(name, v), {});
            else if (v.getType() == XmlRpc::XmlRpcValue::TypeString) c.set(p, 0.0, static_cast<std::string>(v));
            else throw wrong_type(name, v, "a string");
        } catch (const emonav::Error& e) {
            throw emonav::Error("ROS parameter ~" + name + ": " + e.what());
        }
    }
};

}  // namespace

template <class Params>
void read_params(const ros::NodeHandle& nh, const std::vector<ParamSpec<Params>>& table, Params& out) {
    Params p = out;
    std::set<std::string> known;
    for (const auto& spec : table) {
        const std::string name(spec.name);
        known.insert(nh.resolveName(name));
        XmlRpc::XmlRpcValue v;
        if (!nh.getParam(name, v)) continue;
        std::visit(Setter<Params>{name, v, p}, spec.field);
    }
    std::vector<std::string> all;
    if (ros::param::getParamNames(all)) {
        const std::string prefix = nh.getNamespace() + "/";
        for (const std::string& key : all)
            if (key.compare(0, prefix.size(), prefix) == 0 && !known.count(key))
                throw emonav::Error("ROS parameter ~" + key.substr(prefix.size()) +
                                    ": unknown parameter (docs/ros.md lists them)");
    }
    out = p;
}

template void read_params(const ros::NodeHandle&, const std::vector<ParamSpec<NavigatorNodeParams>>&,
                          NavigatorNodeParams&);
template void read_params(const ros::NodeHandle&, const std::vector<ParamSpec<SimNodeParams>>&, SimNodeParams&);

NavigatorNodeParams read_navigator_params(const ros::NodeHandle& private_nh) {
    NavigatorNodeParams p;
    read_params(private_nh, navigator_param_table(), p);
    p.node.validate();
    p.navigator.dwa.control_period = 1.0 / p.node.controller_frequency;
    p.navigator.validate();
    return p;
}

SimNodeParams read_sim_params(const ros::NodeHandle& private_nh) {
    SimNodeParams p;
    read_params(private_nh, sim_param_table(), p);
    p.validate();
    return p;
}

}  // namespace emonav_ros
