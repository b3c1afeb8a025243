#pragma once
/// \file
/// Parameter structs as tables: each entry names one field of a struct (nested structs with '.', e.g.
/// "dwa.max_vel_trans"), its unit, what it does, and how to reach it. One table per struct serves every
/// way a parameter is set by name (scenario overrides, the ROS parameter server) and every place the
/// parameters are listed (docs), so that names, units and descriptions have one home.

#include <cstdio>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "emonav/core/detail/parse_number.hpp"
#include "emonav/core/error.hpp"

namespace emonav::core {

/// A field whose value is one of a few words (an enum), or a composite set from one number (a circular
/// footprint from its radius).
template <class Params>
struct ChoiceField {
    std::string (*get)(const Params&);                             ///< the value as text ("dwa", "0.3")
    void (*set)(Params&, double number, const std::string& text);  ///< from a number or a word; throws emonav::Error
    bool numeric;                                                  ///< set from a number (else from a word)
};

/// One field: its name, unit ("" for none, "1" for a plain ratio), description, and an accessor. The
/// accessors take a mutable struct and return a reference to the field (captureless, so the tables are
/// plain data).
template <class Params>
struct FieldSpec {
    std::string name;
    std::string_view unit;
    std::string_view description;
    std::variant<double& (*)(Params&), int& (*)(Params&), bool& (*)(Params&), std::string& (*)(Params&),
                 ChoiceField<Params>>
        field;
};

/// The entry of `table` named `name`, or nullptr.
template <class Params>
const FieldSpec<Params>* find_field(const std::vector<FieldSpec<Params>>& table, std::string_view name) {
    for (const auto& spec : table)
        if (spec.name == name) return &spec;
    return nullptr;
}

/// Sets the field of `spec` in `params` from scalar text (core::detail::parse_number's rules: the C locale,
/// surrounding blanks ignored): a number ("0.4", "1e-2"), an integer ("8"),
/// "true" / "false", a word of a choice ("dwa"), or any text for a string field. Throws emonav::Error
/// "<where>: <shown_name> = '<text>': must be ..." when it does not parse, or the choice's own error when
/// it rejects the word; `params` is unchanged then. `shown_name` is the name the user wrote (a file's key,
/// a ROS parameter). Ranges are not checked here: the struct's validate() checks them.
template <class Params>
void set_field_from_text(const FieldSpec<Params>& spec, Params& params, const std::string& text, std::string_view where,
                         std::string_view shown_name) {
    const auto fail = [&](std::string_view expected) {
        return field_error(where, shown_name, text, std::string("must be ") + std::string(expected));
    };
    struct Visitor {
        Params& p;
        const std::string& text;
        const decltype(fail)& error;
        void operator()(double& (*f)(Params&)) const {
            double v = 0.0;
            if (detail::parse_number(text, v) != detail::NumberParse::ok) throw error("a number");
            f(p) = v;
        }
        void operator()(int& (*f)(Params&)) const {
            int v = 0;
            if (detail::parse_number(text, v) != detail::NumberParse::ok) throw error("an integer");
            f(p) = v;
        }
        void operator()(bool& (*f)(Params&)) const {
            if (text == "true") f(p) = true;
            else if (text == "false") f(p) = false;
            else throw error("true or false");
        }
        void operator()(std::string& (*f)(Params&)) const { f(p) = text; }
        void operator()(const ChoiceField<Params>& c) const {
            double v = 0.0;
            if (c.numeric && detail::parse_number(text, v) != detail::NumberParse::ok) throw error("a number");
            Params copy = p;
            c.set(copy, v, text);
            p = copy;
        }
    };
    std::visit(Visitor{params, text, fail}, spec.field);
}

/// The value of `spec` in `params` as text: "%g" for numbers, "true" / "false", a choice's word, a string
/// in double quotes.
template <class Params>
std::string field_value_text(const FieldSpec<Params>& spec, const Params& params) {
    Params p = params;  // the accessors return mutable references
    struct Visitor {
        Params& p;
        std::string operator()(double& (*f)(Params&)) const {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", f(p));
            return buf;
        }
        std::string operator()(int& (*f)(Params&)) const { return std::to_string(f(p)); }
        std::string operator()(bool& (*f)(Params&)) const { return f(p) ? "true" : "false"; }
        std::string operator()(std::string& (*f)(Params&)) const { return "\"" + f(p) + "\""; }
        std::string operator()(const ChoiceField<Params>& c) const { return c.get(p); }
    };
    return std::visit(Visitor{p}, spec.field);
}

}  // namespace emonav::core
