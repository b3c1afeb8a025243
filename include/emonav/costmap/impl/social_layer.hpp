// Inline definitions of emonav/costmap/social_layer.hpp, which includes this file at its end: not for direct use.
#pragma once
#include "emonav/core/inline.hpp"
#include "emonav/costmap/social_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "emonav/core/error.hpp"

namespace emonav::costmap {

// ------------------------------------------------------------------------------------------ parameters

EMONAV_INLINE void SocialLayerParams::validate() const {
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

EMONAV_INLINE double SocialLayerParams::standing_reach() const { return front_reach(0.0); }

EMONAV_INLINE double SocialLayerParams::front_reach(double speed) const {
    return std::sqrt(-2.0 * covariance * (1.0 + std::abs(speed) * factor) * std::log(cutoff / amplitude));
}

// ------------------------------------------------------------------------------------------ layer

EMONAV_INLINE SocialLayer::SocialLayer(const SocialLayerParams& params) : params_(params) {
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
    const std::size_t table_cells = static_cast<std::size_t>(kTableSlots) * (kTableBins + 1);
    table_thr_.assign(table_cells, 0.0);
    table_lo_.assign(table_cells, 0);
    table_hi_.assign(table_cells, 0);
    for (std::size_t i = 0; i < kBoundarySamples; ++i) {
        const double th = 2.0 * core::kPi * static_cast<double>(i) / static_cast<double>(kBoundarySamples);
        ray_cos_[i] = std::cos(th);
        ray_sin_[i] = std::sin(th);
    }
    // lut_[i]: the first level whose bound is >= the lower edge of bin i.
    int j = 0;
    for (int i = 0; i <= kLutBins; ++i) {
        const double q_lo = q_max_ * static_cast<double>(i) / kLutBins;
        while (j < level_count_ - 1 && level_q_[static_cast<std::size_t>(j)] < q_lo) ++j;
        lut_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(j);
    }
}

EMONAV_INLINE int SocialLayer::level_of(double q) const {
    const int bin = std::min(kLutBins, static_cast<int>(q * (kLutBins / q_max_)));
    int j = lut_[static_cast<std::size_t>(bin)];
    while (j < level_count_ - 1 && q > level_q_[static_cast<std::size_t>(j)]) ++j;
    return j;
}

EMONAV_INLINE void SocialLayer::prepare(Entry& e, const proxemics::Person& p, double radius, double time) const {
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
    // Box of the written set. Outer bound: it lies within ((front half-ellipse) U (rear half-disc)) (+)
    // disc(radius), whose support in a world direction is exact for a standing person.
    const double a = std::sqrt(2.0 * var_front * q_max_);           // reach ahead
    const double b = std::sqrt(2.0 * params_.covariance * q_max_);  // reach sideways and behind
    const auto support = [&](double wx, double wy) {
        const double px = e.cos_h * wx + e.sin_h * wy;
        const double py = -e.sin_h * wx + e.cos_h * wy;
        const double front = px > 0.0 ? std::sqrt(a * a * px * px + b * b * py * py) : b * std::abs(py);
        const double rear = px < 0.0 ? b : b * std::abs(py);
        return std::max(front, rear) + e.radius + 1e-9;
    };
    double max_x = support(1.0, 0.0), max_y = support(0.0, 1.0);
    double min_x = support(-1.0, 0.0), min_y = support(0.0, -1.0);
    if (moving) {
        // Tighter for a lobe: the boundary r + rho(theta) sampled on kBoundarySamples rays, padded by 1 % of
        // the longest reach (far more than the sampling error), never beyond the outer bound.
        double sx_max = 0.0, sy_max = 0.0, sx_min = 0.0, sy_min = 0.0;
        const double k = 2.0 * q_max_;
        for (std::size_t i = 0; i < kBoundarySamples; ++i) {
            const double c = ray_cos_[i], s = ray_sin_[i];
            const double rho = c > 0.0 ? std::sqrt(k / (c * c / var_front + s * s / params_.covariance)) : b;
            const double len = e.radius + rho;
            const double wx = len * (e.cos_h * c - e.sin_h * s);
            const double wy = len * (e.sin_h * c + e.cos_h * s);
            sx_max = std::max(sx_max, wx);
            sy_max = std::max(sy_max, wy);
            sx_min = std::max(sx_min, -wx);
            sy_min = std::max(sy_min, -wy);
        }
        const double pad = 0.01 * (e.radius + a) + 1e-9;
        max_x = std::min(max_x, sx_max + pad);
        max_y = std::min(max_y, sy_max + pad);
        min_x = std::min(min_x, sx_min + pad);
        min_y = std::min(min_y, sy_min + pad);
    }
    e.box = WorldBounds{};
    e.box.expand(e.position.x() + max_x, e.position.y() + max_y);
    e.box.expand(e.position.x() - min_x, e.position.y() - min_y);
}

EMONAV_INLINE void SocialLayer::set_people(const std::vector<proxemics::Person>& people,
                                           const proxemics::ProxemicsPolicy& policy, double time) {
    require(std::isfinite(time), "SocialLayer::set_people", "time", time, "must be finite");
    // Validate everything and compute every radius before touching the entries.
    scratch_radii_.resize(people.size());
    for (std::size_t i = 0; i < people.size(); ++i) {
        people[i].validate("SocialLayer::set_people: person");
        scratch_radii_[i] = policy.radius(people[i]);
    }
    apply_people(people, time);
}

EMONAV_INLINE void SocialLayer::set_people(const std::vector<proxemics::Person>& people,
                                           const std::vector<double>& radii, double time) {
    require(std::isfinite(time), "SocialLayer::set_people", "time", time, "must be finite");
    if (radii.size() != people.size())
        throw field_error("SocialLayer::set_people", "radii.size()", radii.size(),
                          "must equal people.size() = " + std::to_string(people.size()));
    for (std::size_t i = 0; i < people.size(); ++i) {
        people[i].validate("SocialLayer::set_people: person");
        require(std::isfinite(radii[i]) && radii[i] >= 0.0, "SocialLayer::set_people", "radii[i]", radii[i],
                "must be finite and >= 0");
    }
    scratch_radii_.assign(radii.begin(), radii.end());
    apply_people(people, time);
}

EMONAV_INLINE void SocialLayer::apply_people(const std::vector<proxemics::Person>& people, double time) {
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

EMONAV_INLINE void SocialLayer::update_bounds(const UpdateContext& context, WorldBounds& bounds) {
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

EMONAV_INLINE void SocialLayer::reset() {
    entries_.clear();
    for (TableSlot& t : tables_) t = TableSlot{};
    for (Miss& m : misses_) m = Miss{};
    previous_ = WorldBounds{};
}

EMONAV_INLINE double SocialLayer::radius_of(int id) const {
    for (const Entry& e : entries_)
        if (e.id == id) return e.radius;
    return -1.0;
}

EMONAV_INLINE std::uint8_t SocialLayer::entry_cost(const Entry& e, double dx, double dy) const {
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

EMONAV_INLINE std::uint8_t SocialLayer::cost_at(const core::Vec2& point) const {
    std::uint8_t best = 0;
    if (!point.allFinite()) return best;
    for (const Entry& e : entries_)
        best = std::max(best, entry_cost(e, point.x() - e.position.x(), point.y() - e.position.y()));
    return best;
}

EMONAV_INLINE void SocialLayer::draw_zone(const Entry& e, Costmap2D& master, const CellWindow& w) const {
    const double res = master.resolution();
    const double inv_res = 1.0 / res;
    const double ox = master.origin().x() + 0.5 * res - e.position.x();  // dx of column 0
    const double oy = master.origin().y() + 0.5 * res - e.position.y();  // dy of row 0
    const double r2 = e.radius * e.radius;
    const auto zone = static_cast<std::uint8_t>(params_.zone_cost);
    const bool overwrite = params_.overwrite_unknown;
    const unsigned stride = master.size_x();
    std::uint8_t* data = master.data();
    // The zone is d2 <= r^2 with d2 computed exactly as the drawing functions do; the square root only
    // places the span, whose ends are then settled by that test.
    auto inside = [&](int x, double dy2) {
        const double dx = ox + x * res;
        return dx * dx + dy2 <= r2;
    };
    for (int y = w.min_y; y < w.max_y; ++y) {
        const double dy = oy + y * res;
        const double dy2 = dy * dy;
        if (dy2 > r2) continue;
        const double half = std::sqrt(r2 - dy2);
        int x0 = std::max(w.min_x, static_cast<int>(std::ceil((-half - ox) * inv_res)));
        int x1 = std::min(w.max_x - 1, static_cast<int>(std::floor((half - ox) * inv_res)));
        while (x0 > w.min_x && inside(x0 - 1, dy2)) --x0;
        while (x0 <= x1 && !inside(x0, dy2)) ++x0;
        while (x1 < w.max_x - 1 && inside(x1 + 1, dy2)) ++x1;
        while (x1 >= x0 && !inside(x1, dy2)) --x1;
        std::uint8_t* row = data + static_cast<std::size_t>(y) * stride;
        if (overwrite) {
            for (int x = x0; x <= x1; ++x) row[x] = row[x] == cost::unknown ? zone : std::max(row[x], zone);
        } else {
            for (int x = x0; x <= x1; ++x) row[x] = std::max(row[x], zone);  // keeps NO_INFORMATION (255)
        }
    }
}

EMONAV_INLINE void SocialLayer::draw_radial(const Entry& e, Costmap2D& master, const CellWindow& w) const {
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
                if (saturated(cell)) continue;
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

EMONAV_INLINE void SocialLayer::draw_general(const Entry& e, int slot, Costmap2D& master, const CellWindow& w) const {
    const double res = master.resolution();
    const double ox = master.origin().x() + 0.5 * res - e.position.x();
    const double oy = master.origin().y() + 0.5 * res - e.position.y();
    const unsigned stride = master.size_x();
    std::uint8_t* data = master.data();
    // Behind the person (mx <= 0) the cost depends on the distance only: the radial table when there is one.
    const TableSlot* t = slot >= 0 ? &tables_[static_cast<std::size_t>(slot)] : nullptr;
    const std::size_t base = static_cast<std::size_t>(std::max(slot, 0)) * (kTableBins + 1);
    const double* thr = table_thr_.data() + base;
    const std::uint8_t* lo = table_lo_.data() + base;
    const std::uint8_t* hi = table_hi_.data() + base;
    const double a = std::sqrt(q_max_ / e.inv2var_front) + e.radius;  // reach ahead, the largest
    const double outer2 = a * a;
    const double r = e.radius, r2 = r * r;
    const auto zone = static_cast<std::uint8_t>(params_.zone_cost);
    const double bins_per_q = kLutBins / q_max_;
    const double inv_res = 1.0 / res;
    const std::uint8_t top = level_value_[0];  // the Gaussian's peak: a cell at or above it cannot change
    const bool overwrite = params_.overwrite_unknown;
    // Locals, not members: the byte stores into the map may alias anything, so members would be reloaded
    // after every store.
    const double cos_h = e.cos_h, sin_h = e.sin_h, front = e.inv2var_front, side = inv2var_, q_max = q_max_;
    const int last_level = level_count_ - 1;
    const double max_d2 = t ? t->max_d2 : 0.0, inv_bin = t ? t->inv_bin : 0.0;
    for (int y = w.min_y; y < w.max_y; ++y) {
        const double dy = oy + y * res;
        if (dy * dy > outer2) continue;
        std::uint8_t* row = data + static_cast<std::size_t>(y) * stride;
        // The columns within the reach on this row, one column wider on each side than the square root
        // says; the exact test below decides.
        const double half = std::sqrt(outer2 - dy * dy);
        const int x0 = std::max(w.min_x, static_cast<int>(std::floor((-half - ox) * inv_res)) - 1);
        const int x1 = std::min(w.max_x - 1, static_cast<int>(std::ceil((half - ox) * inv_res)) + 1);
        for (int x = x0; x <= x1; ++x) {
            const std::uint8_t c = row[x];
            if (c >= top && (c != cost::unknown || !overwrite)) continue;  // saturated
            const double dx = ox + x * res;
            const double d2 = dx * dx + dy * dy;
            if (d2 > outer2) continue;
            const double mx = cos_h * dx + sin_h * dy;
            std::uint8_t v;
            if (mx <= 0.0 && t) {
                if (d2 > max_d2) continue;
                const int i = std::min(kTableBins, static_cast<int>(d2 * inv_bin));
                v = d2 > thr[i] ? hi[i] : lo[i];
            } else if (r > 0.0 && d2 <= r2) {
                v = zone;
            } else {
                const double my = -sin_h * dx + cos_h * dy;
                double q = mx * mx * (mx > 0.0 ? front : side) + my * my * side;
                if (r > 0.0) {
                    const double f = 1.0 - r / std::sqrt(d2);
                    q *= f * f;
                }
                if (!(q <= q_max)) continue;
                int j = lut_[static_cast<std::size_t>(std::min(kLutBins, static_cast<int>(q * bins_per_q)))];
                while (j < last_level && q > level_q_[static_cast<std::size_t>(j)]) ++j;
                v = level_value_[static_cast<std::size_t>(j)];
            }
            if (v != 0) row[x] = c == cost::unknown ? v : std::max(c, v);
        }
    }
}

EMONAV_INLINE int SocialLayer::table_for(double radius) {
    int victim = -1;
    for (int i = 0; i < kTableSlots; ++i) {
        TableSlot& t = tables_[static_cast<std::size_t>(i)];
        if (t.radius == radius) {
            t.used = cycle_;
            return t.exact ? i : -1;
        }
        if (t.used != cycle_ && (victim < 0 || t.used < tables_[static_cast<std::size_t>(victim)].used)) victim = i;
    }
    // A table pays off only when it is reused: build it for a radius met a second time (earlier in this
    // cycle or in the previous one). A radius seen once (continuous affect, a one-off confidence) is drawn
    // directly, so varying radii never rebuild tables every cycle.
    bool repeat = false;
    std::size_t oldest = 0;
    for (std::size_t i = 0; i < misses_.size(); ++i) {
        if (misses_[i].radius == radius && misses_[i].cycle + 1 >= cycle_) repeat = true;
        if (misses_[i].cycle < misses_[oldest].cycle) oldest = i;
    }
    if (!repeat) {
        misses_[oldest] = {radius, cycle_};
        return -1;
    }
    if (victim < 0) return -1;  // more distinct radii this cycle than slots
    build_table(victim, radius);
    return tables_[static_cast<std::size_t>(victim)].exact ? victim : -1;
}

EMONAV_INLINE void SocialLayer::build_table(int slot, double radius) {
    TableSlot& t = tables_[static_cast<std::size_t>(slot)];
    t.radius = radius;
    t.used = cycle_;
    // Bounds on d2, ascending, each with the value written up to (and including) it.
    std::array<double, 258> bound{};
    std::array<std::uint8_t, 258> value{};
    int n = 0;
    if (radius > 0.0) {
        bound[0] = radius * radius;
        value[0] = static_cast<std::uint8_t>(params_.zone_cost);
        n = 1;
    }
    for (int j = 0; j < level_count_; ++j) {
        const double r = radius + level_e_[static_cast<std::size_t>(j)];
        const double b = r * r;
        if (n > 0 && b <= bound[static_cast<std::size_t>(n - 1)]) continue;  // a level of zero width
        bound[static_cast<std::size_t>(n)] = b;
        value[static_cast<std::size_t>(n)] = level_value_[static_cast<std::size_t>(j)];
        ++n;
    }
    t.max_d2 = bound[static_cast<std::size_t>(n - 1)];
    t.inv_bin = kTableBins / t.max_d2;
    const double width = t.max_d2 / kTableBins;
    const std::size_t base = static_cast<std::size_t>(slot) * (kTableBins + 1);
    t.exact = true;
    int p = 0;
    for (int i = 0; i <= kTableBins; ++i) {
        const double lo = i * width, hi = (i + 1) * width;
        while (p < n && bound[static_cast<std::size_t>(p)] < lo) ++p;
        const std::size_t k = base + static_cast<std::size_t>(i);
        if (p == n) {
            table_lo_[k] = table_hi_[k] = 0;
            table_thr_[k] = std::numeric_limits<double>::infinity();
            continue;
        }
        table_lo_[k] = value[static_cast<std::size_t>(p)];
        if (bound[static_cast<std::size_t>(p)] < hi) {
            table_thr_[k] = bound[static_cast<std::size_t>(p)];
            table_hi_[k] = p + 1 < n ? value[static_cast<std::size_t>(p + 1)] : 0;
            if (p + 1 < n && bound[static_cast<std::size_t>(p + 1)] < hi) t.exact = false;
        } else {
            table_thr_[k] = std::numeric_limits<double>::infinity();
            table_hi_[k] = table_lo_[k];
        }
    }
}

EMONAV_INLINE void SocialLayer::draw_table(const Entry& e, int slot, Costmap2D& master, const CellWindow& w) const {
    const TableSlot& t = tables_[static_cast<std::size_t>(slot)];
    const std::size_t base = static_cast<std::size_t>(slot) * (kTableBins + 1);
    const double* thr = table_thr_.data() + base;
    const std::uint8_t* lo = table_lo_.data() + base;
    const std::uint8_t* hi = table_hi_.data() + base;
    const double res = master.resolution();
    const double inv_res = 1.0 / res;
    const double ox = master.origin().x() + 0.5 * res - e.position.x();  // dx of column 0
    const double oy = master.origin().y() + 0.5 * res - e.position.y();  // dy of row 0
    const bool overwrite = params_.overwrite_unknown;
    const std::uint8_t top = level_value_[0];  // the Gaussian's peak: a cell at or above it cannot change
    const unsigned stride = master.size_x();
    std::uint8_t* data = master.data();
    for (int y = w.min_y; y < w.max_y; ++y) {
        const double dy = oy + y * res;
        const double dy2 = dy * dy;
        if (dy2 > t.max_d2) continue;
        // Columns whose centre lies within the reach on this row: |ox + x res| <= half.
        const double half = std::sqrt(t.max_d2 - dy2);
        const int x0 = std::max(w.min_x, static_cast<int>(std::ceil((-half - ox) * inv_res)));
        const int x1 = std::min(w.max_x - 1, static_cast<int>(std::floor((half - ox) * inv_res)));
        std::uint8_t* row = data + static_cast<std::size_t>(y) * stride;
        const auto graded = [&](int from, int to) {  // [from, to]
            for (int x = from; x <= to; ++x) {
                const std::uint8_t c = row[x];
                if (c >= top && (c != cost::unknown || !overwrite)) continue;  // saturated
                const double dx = ox + x * res;
                const double d2 = dx * dx + dy2;
                const int i = std::min(kTableBins, static_cast<int>(d2 * t.inv_bin));
                const std::uint8_t v = d2 > thr[i] ? hi[i] : lo[i];
                row[x] = c == cost::unknown ? (v ? v : c) : std::max(c, v);
            }
        };
        // The zone's columns on this row, well inside r (a margin of 1e-9 of a cell keeps ties for the
        // table), were written by draw_zone: only the columns around them need the table.
        const double zone2 = t.radius * t.radius - dy2;
        if (t.radius > 0.0 && zone2 > 0.0) {
            const double zhalf = std::sqrt(zone2) - 1e-9 * res;
            const int z0 = std::max(x0, static_cast<int>(std::ceil((-zhalf - ox) * inv_res)));
            const int z1 = std::min(x1, static_cast<int>(std::floor((zhalf - ox) * inv_res)));
            if (z0 <= z1) {
                graded(x0, z0 - 1);
                graded(z1 + 1, x1);
                continue;
            }
        }
        graded(x0, x1);
    }
}

EMONAV_INLINE void SocialLayer::update_costs(Costmap2D& master, const CellWindow& window) {
    ++cycle_;
    const CellWindow clipped = master.clip(window);
    if (clipped.empty()) return;
    auto window_of = [&](const Entry& e) {
        const CellWindow ew =
            master.window_of(core::Vec2(e.box.min_x, e.box.min_y), core::Vec2(e.box.max_x, e.box.max_y));
        return CellWindow{std::max(ew.min_x, clipped.min_x), std::max(ew.min_y, clipped.min_y),
                          std::min(ew.max_x, clipped.max_x), std::min(ew.max_y, clipped.max_y)};
    };
    // Max combination does not depend on the order: every zone first, so that the Gaussians skip the cells
    // a zone (or anything else at or above the Gaussian's peak) already holds.
    for (const Entry& e : entries_) {
        const CellWindow w = window_of(e);
        if (!w.empty() && e.radius > 0.0) draw_zone(e, master, w);
    }
    for (const Entry& e : entries_) {
        const CellWindow w = window_of(e);
        if (w.empty()) continue;
        const int slot = table_for(e.radius);
        if (!e.radial) draw_general(e, slot, master, w);
        else if (slot >= 0) draw_table(e, slot, master, w);
        else draw_radial(e, master, w);
    }
}

}  // namespace emonav::costmap
