#include "emonav/costmap/social_layer.hpp"

#include <algorithm>
#include <cmath>

#include "emonav/core/error.hpp"

namespace emonav::costmap {

// ------------------------------------------------------------------------------------------ parameters

void SocialLayerParams::validate() const {
    constexpr std::string_view self = "SocialLayerParams";
    require(std::isfinite(amplitude) && amplitude > 0.0 && amplitude <= 252.0, self, "amplitude", amplitude,
            "must lie in (0, 252]: people are never inscribed or lethal through the Gaussian");
    require(std::isfinite(cutoff) && cutoff > 0.0 && cutoff < amplitude, self, "cutoff", cutoff,
            "must lie in (0, amplitude)");
    require(std::isfinite(covariance) && covariance > 0.0, self, "covariance", covariance, "must be finite and > 0");
    require(std::isfinite(factor) && factor >= 0.0, self, "factor", factor, "must be finite and >= 0");
    require(std::isfinite(keep_time) && keep_time >= 0.0, self, "keep_time", keep_time, "must be finite and >= 0");
    require(std::isfinite(still_speed) && still_speed >= 0.0, self, "still_speed", still_speed,
            "must be finite and >= 0");
    require(zone_cost >= cost::inscribed && zone_cost <= cost::lethal, self, "zone_cost", zone_cost,
            "must lie in [253, 254]");
}

double SocialLayerParams::standing_reach() const { return front_reach(0.0); }

double SocialLayerParams::front_reach(double speed) const {
    return std::sqrt(-2.0 * covariance * (1.0 + std::abs(speed) * factor) * std::log(cutoff / amplitude));
}

// ------------------------------------------------------------------------------------------ layer

SocialLayer::SocialLayer(const SocialLayerParams& params) : params_(params) {
    params_.validate();
    inv2var_ = 1.0 / (2.0 * params_.covariance);
    q_max_ = std::log(params_.amplitude / params_.cutoff);
    // Levels: value k is written where k <= a < k + 1, i.e. q in (ln(A/(k+1)), ln(A/k)]; the lowest value
    // floor(cutoff) extends to q_max (a >= cutoff).
    const int top = static_cast<int>(std::floor(params_.amplitude));
    const int bottom = static_cast<int>(std::floor(params_.cutoff));
    level_count_ = 0;
    for (int k = top; k >= bottom; --k) {
        const double q = (k == bottom) ? q_max_ : std::log(params_.amplitude / k);
        level_value_[static_cast<std::size_t>(level_count_)] = static_cast<std::uint8_t>(k);
        level_q_[static_cast<std::size_t>(level_count_)] = std::min(q, q_max_);
        level_e_[static_cast<std::size_t>(level_count_)] = std::sqrt(2.0 * params_.covariance * std::min(q, q_max_));
        ++level_count_;
    }
    // lut_[i]: the first level whose bound is >= the lower edge of bin i.
    int j = 0;
    for (int i = 0; i <= kLutBins; ++i) {
        const double q_lo = q_max_ * static_cast<double>(i) / kLutBins;
        while (j < level_count_ - 1 && level_q_[static_cast<std::size_t>(j)] < q_lo) ++j;
        lut_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(j);
    }
}

int SocialLayer::level_of(double q) const {
    const int bin = std::min(kLutBins, static_cast<int>(q * (kLutBins / q_max_)));
    int j = lut_[static_cast<std::size_t>(bin)];
    while (j < level_count_ - 1 && q > level_q_[static_cast<std::size_t>(j)]) ++j;
    return j;
}

void SocialLayer::prepare(Entry& e, const proxemics::Person& p, double radius, double time) const {
    e.id = p.id;
    e.position = p.position;
    const double speed = p.velocity.norm();
    const double heading = p.heading();
    e.cos_h = std::cos(heading);
    e.sin_h = std::sin(heading);
    e.radius = params_.use_personal_zone ? radius : 0.0;
    const bool moving = speed > params_.still_speed && params_.factor > 0.0;
    const double var_front = params_.covariance * (1.0 + (moving ? speed * params_.factor : 0.0));
    e.inv2var_front = 1.0 / (2.0 * var_front);
    e.radial = !moving;
    e.stamp = time;
    // The written set lies within ((front half-ellipse) U (rear half-disc)) (+) disc(radius), whose support
    // in a world direction w is computed in the person's frame (x along the heading).
    const double a = std::sqrt(2.0 * var_front * q_max_);           // reach ahead
    const double b = std::sqrt(2.0 * params_.covariance * q_max_);  // reach sideways and behind
    const auto support = [&](double wx, double wy) {
        const double px = e.cos_h * wx + e.sin_h * wy;
        const double py = -e.sin_h * wx + e.cos_h * wy;
        const double front = px > 0.0 ? std::sqrt(a * a * px * px + b * b * py * py) : b * std::abs(py);
        const double rear = px < 0.0 ? b : b * std::abs(py);
        return std::max(front, rear) + e.radius + 1e-9;
    };
    e.box = WorldBounds{};
    e.box.expand(e.position.x() + support(1.0, 0.0), e.position.y() + support(0.0, 1.0));
    e.box.expand(e.position.x() - support(-1.0, 0.0), e.position.y() - support(0.0, -1.0));
}

void SocialLayer::set_people(const std::vector<proxemics::Person>& people, const proxemics::ProxemicsPolicy& policy,
                             double time) {
    require(std::isfinite(time), "SocialLayer::set_people", "time", time, "must be finite");
    // Validate everything and compute every radius before touching the entries.
    scratch_radii_.resize(people.size());
    for (std::size_t i = 0; i < people.size(); ++i) {
        people[i].validate("SocialLayer::set_people: person");
        scratch_radii_[i] = policy.radius(people[i]);
    }
    // Anonymous entries are replaced wholesale.
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [](const Entry& e) { return e.id < 0; }),
                   entries_.end());
    for (std::size_t i = 0; i < people.size(); ++i) {
        const proxemics::Person& p = people[i];
        Entry* slot = nullptr;
        if (p.id >= 0)
            for (Entry& e : entries_)
                if (e.id == p.id) {
                    slot = &e;
                    break;
                }
        if (!slot) {
            entries_.emplace_back();
            slot = &entries_.back();
        }
        prepare(*slot, p, scratch_radii_[i], time);
    }
}

void SocialLayer::update_bounds(const UpdateContext& context, WorldBounds& bounds) {
    if (std::isfinite(context.time)) {
        const double keep = params_.keep_time;
        entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                      [&](const Entry& e) { return context.time - e.stamp > keep; }),
                       entries_.end());
    }
    WorldBounds current;
    for (const Entry& e : entries_) current.expand(e.box);
    bounds.expand(current);
    bounds.expand(previous_);
    previous_ = current;
}

void SocialLayer::reset() {
    entries_.clear();
    previous_ = WorldBounds{};
}

double SocialLayer::radius_of(int id) const {
    for (const Entry& e : entries_)
        if (e.id == id) return e.radius;
    return -1.0;
}

std::uint8_t SocialLayer::entry_cost(const Entry& e, double dx, double dy) const {
    const double d2 = dx * dx + dy * dy;
    const double r = e.radius;
    if (r > 0.0 && d2 <= r * r) return static_cast<std::uint8_t>(params_.zone_cost);
    const double mx = e.cos_h * dx + e.sin_h * dy;
    const double my = -e.sin_h * dx + e.cos_h * dy;
    double q = mx * mx * (mx > 0.0 ? e.inv2var_front : inv2var_) + my * my * inv2var_;
    if (r > 0.0) {
        const double d = std::sqrt(d2);
        const double f = (d - r) / d;
        q *= f * f;
    }
    if (!(q <= q_max_)) return 0;
    return level_value_[static_cast<std::size_t>(level_of(q))];
}

std::uint8_t SocialLayer::cost_at(const core::Vec2& point) const {
    std::uint8_t best = 0;
    if (!point.allFinite()) return best;
    for (const Entry& e : entries_)
        best = std::max(best, entry_cost(e, point.x() - e.position.x(), point.y() - e.position.y()));
    return best;
}

namespace {

/// Max combination of one cell; NO_INFORMATION is kept unless `overwrite_unknown`.
inline void combine(std::uint8_t& cell, std::uint8_t value, bool overwrite_unknown) {
    if (cell == cost::unknown) {
        if (overwrite_unknown) cell = value;
    } else if (cell < value) {
        cell = value;
    }
}

}  // namespace

void SocialLayer::draw_radial(const Entry& e, Costmap2D& master, const CellWindow& w) const {
    const double res = master.resolution();
    const double ox = master.origin().x() + 0.5 * res - e.position.x();  // dx of column 0
    const double oy = master.origin().y() + 0.5 * res - e.position.y();  // dy of row 0
    const double r = e.radius;
    const bool zone = r > 0.0;
    const auto zone_value = static_cast<std::uint8_t>(params_.zone_cost);
    const double outer = r + level_e_[static_cast<std::size_t>(level_count_ - 1)];
    const double outer2 = outer * outer;
    const bool keep_unknown = !params_.overwrite_unknown;
    const long centre_col = static_cast<long>(std::floor((e.position.x() - master.origin().x()) / res));
    const auto bound = [&](int j) {
        if (j < 0) return r * r;
        const double t = r + level_e_[static_cast<std::size_t>(j)];
        return t * t;
    };
    const int first = zone ? -1 : 0;
    const int last = level_count_ - 1;
    const unsigned stride = master.size_x();
    std::uint8_t* data = master.data();

    for (int y = w.min_y; y < w.max_y; ++y) {
        const double dy = oy + y * res;
        const double dy2 = dy * dy;
        if (dy2 > outer2) continue;
        std::uint8_t* row = data + static_cast<std::size_t>(y) * stride;
        // Walk outward from the centre column in both directions: the distance only grows, so the level
        // index only moves down the table.
        const auto walk = [&](long x, long end, long step) {
            int j = first;
            double t = bound(j);
            for (; x != end; x += step) {
                const double dx = ox + static_cast<double>(x) * res;
                const double d2 = dx * dx + dy2;
                while (d2 > t) {
                    if (j == last) return;
                    t = bound(++j);
                }
                std::uint8_t& cell = row[x];
                const std::uint8_t v = j < 0 ? zone_value : level_value_[static_cast<std::size_t>(j)];
                if (cell == cost::unknown) {
                    if (!keep_unknown) cell = v;
                } else if (cell < v) {
                    cell = v;
                }
            }
        };
        const long right_start = std::max<long>(w.min_x, centre_col);
        if (right_start < w.max_x) walk(right_start, w.max_x, +1);
        const long left_start = std::min<long>(w.max_x - 1, centre_col - 1);
        if (left_start >= w.min_x) walk(left_start, w.min_x - 1, -1);
    }
}

void SocialLayer::draw_general(const Entry& e, Costmap2D& master, const CellWindow& w) const {
    const double res = master.resolution();
    const double ox = master.origin().x() + 0.5 * res - e.position.x();
    const double oy = master.origin().y() + 0.5 * res - e.position.y();
    const unsigned stride = master.size_x();
    std::uint8_t* data = master.data();
    for (int y = w.min_y; y < w.max_y; ++y) {
        const double dy = oy + y * res;
        std::uint8_t* row = data + static_cast<std::size_t>(y) * stride;
        for (int x = w.min_x; x < w.max_x; ++x) {
            const std::uint8_t v = entry_cost(e, ox + x * res, dy);
            if (v != 0) combine(row[x], v, params_.overwrite_unknown);
        }
    }
}

void SocialLayer::update_costs(Costmap2D& master, const CellWindow& window) {
    const CellWindow clipped = master.clip(window);
    if (clipped.empty()) return;
    for (const Entry& e : entries_) {
        const CellWindow ew = master.window_of(core::Vec2(e.box.min_x, e.box.min_y), core::Vec2(e.box.max_x, e.box.max_y));
        const CellWindow w{std::max(ew.min_x, clipped.min_x), std::max(ew.min_y, clipped.min_y),
                           std::min(ew.max_x, clipped.max_x), std::min(ew.max_y, clipped.max_y)};
        if (w.empty()) continue;
        if (e.radial)
            draw_radial(e, master, w);
        else
            draw_general(e, master, w);
    }
}

}  // namespace emonav::costmap
