#include "emonav/planning/detail/dwa_grids.hpp"

#include <algorithm>

#include "emonav/costmap/cost_values.hpp"

namespace emonav::planning::detail {

void ChamferField::reserve(std::size_t cells) {
    dist_.reserve(cells);
    blocked_.reserve(cells);
    next_.reserve(cells);
    prev_.reserve(cells);
}

void ChamferField::reset(const costmap::Costmap2D& map, const costmap::CellWindow& window, std::uint8_t block_from) {
    window_ = window;
    seeds_ = 0;
    queued_ = 0;
    heads_.fill(-1);
    const std::size_t n = window.cell_count();
    dist_.assign(n, kUnreachable);  // no reallocation once capacity suffices
    blocked_.resize(n);
    next_.resize(n);
    prev_.resize(n);
    const int w = window.width();
    for (int my = window.min_y; my < window.max_y; ++my) {
        const std::uint8_t* row = map.data() + map.index(static_cast<unsigned>(window.min_x), static_cast<unsigned>(my));
        std::uint8_t* out = blocked_.data() + static_cast<std::size_t>(my - window.min_y) * static_cast<std::size_t>(w);
        for (int i = 0; i < w; ++i) out[i] = row[i] >= block_from ? 1 : 0;
    }
}

void ChamferField::link(std::int32_t i, std::int32_t d) {
    const std::size_t b = static_cast<std::size_t>(d) & 7u;
    const std::int32_t head = heads_[b];
    next_[static_cast<std::size_t>(i)] = head;
    prev_[static_cast<std::size_t>(i)] = -1;
    if (head >= 0) prev_[static_cast<std::size_t>(head)] = i;
    heads_[b] = i;
    ++queued_;
}

void ChamferField::unlink(std::int32_t i, std::int32_t d) {
    const std::size_t b = static_cast<std::size_t>(d) & 7u;
    const std::int32_t p = prev_[static_cast<std::size_t>(i)], n = next_[static_cast<std::size_t>(i)];
    if (p >= 0) next_[static_cast<std::size_t>(p)] = n;
    else heads_[b] = n;
    if (n >= 0) prev_[static_cast<std::size_t>(n)] = p;
    --queued_;
}

bool ChamferField::add_seed(int mx, int my) {
    if (!window_.contains(mx, my)) return false;
    const std::size_t i = local(mx, my);
    if (blocked_[i]) return false;
    if (dist_[i] != 0) {
        dist_[i] = 0;
        link(static_cast<std::int32_t>(i), 0);
        ++seeds_;
    }
    return true;
}

void ChamferField::propagate() {
    const int w = window_.width();
    const int h = window_.height();
    for (std::int32_t current = 0; queued_ > 0; ++current) {
        std::int32_t& head = heads_[static_cast<std::size_t>(current) & 7u];
        while (head >= 0) {
            // Every queued distance lies in [current, current + 7], so this bucket holds distance `current`.
            const std::int32_t i = head;
            unlink(i, current);
            const int x = i % w;
            const int y = i / w;
            const bool left = x > 0, right = x + 1 < w, down = y > 0, up = y + 1 < h;
            auto relax = [&](int j, std::int32_t step) {
                const std::int32_t d = current + step;
                std::int32_t& dj = dist_[static_cast<std::size_t>(j)];
                if (blocked_[static_cast<std::size_t>(j)] || d >= dj) return;
                if (dj != kUnreachable) unlink(j, dj);
                dj = d;
                link(j, d);
            };
            if (left) relax(i - 1, 5);
            if (right) relax(i + 1, 5);
            if (down) relax(i - w, 5);
            if (up) relax(i + w, 5);
            // Diagonals only when both orthogonal neighbours are free (no corner cutting).
            if (left && down && !blocked_[static_cast<std::size_t>(i - 1)] && !blocked_[static_cast<std::size_t>(i - w)])
                relax(i - w - 1, 7);
            if (right && down && !blocked_[static_cast<std::size_t>(i + 1)] && !blocked_[static_cast<std::size_t>(i - w)])
                relax(i - w + 1, 7);
            if (left && up && !blocked_[static_cast<std::size_t>(i - 1)] && !blocked_[static_cast<std::size_t>(i + w)])
                relax(i + w - 1, 7);
            if (right && up && !blocked_[static_cast<std::size_t>(i + 1)] && !blocked_[static_cast<std::size_t>(i + w)])
                relax(i + w + 1, 7);
        }
    }
}

namespace {

// One-dimensional squared distance transform of f[0..n) into d[0..n) (Felzenszwalb & Huttenlocher 2012,
// "Distance Transforms of Sampled Functions", algorithm DT(f)). v and z are scratch of size n and n + 1.
void transform_1d(const float* f, float* d, int n, int* v, float* z, std::size_t stride) {
    // Only finite samples carry a parabola; kFar samples are "no obstacle".
    int k = -1;
    for (int q = 0; q < n; ++q) {
        const float fq = f[static_cast<std::size_t>(q) * stride];
        if (fq >= ClearanceField::kFar) continue;
        float s = 0.0f;
        while (k >= 0) {
            const int p = v[k];
            const float fp = f[static_cast<std::size_t>(p) * stride];
            s = ((fq + static_cast<float>(q) * static_cast<float>(q)) -
                 (fp + static_cast<float>(p) * static_cast<float>(p))) /
                (2.0f * static_cast<float>(q - p));
            if (s > z[k]) break;
            --k;
        }
        if (k < 0) {
            k = 0;
            v[0] = q;
            z[0] = -ClearanceField::kFar;
        } else {
            ++k;
            v[k] = q;
            z[k] = s;
        }
        z[k + 1] = ClearanceField::kFar;
    }
    if (k < 0) {
        for (int q = 0; q < n; ++q) d[static_cast<std::size_t>(q) * stride] = ClearanceField::kFar;
        return;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < static_cast<float>(q)) ++k;
        const float dq = static_cast<float>(q - v[k]);
        d[static_cast<std::size_t>(q) * stride] = dq * dq + f[static_cast<std::size_t>(v[k]) * stride];
    }
}

}  // namespace

void ClearanceField::reserve(std::size_t cells, std::size_t side) {
    d2_.reserve(cells);
    f_.reserve(cells);
    v_.reserve(side);
    z_.reserve(side + 1);
}

void ClearanceField::compute(const costmap::Costmap2D& map, const costmap::CellWindow& window, bool unknown_is_obstacle) {
    window_ = window;
    const int w = window.width();
    const int h = window.height();
    const std::size_t n = window.cell_count();
    d2_.resize(n);
    f_.resize(n);
    const std::size_t longest = static_cast<std::size_t>(std::max(w, h));
    v_.resize(longest);
    z_.resize(longest + 1);
    if (n == 0) return;
    bool any = false;
    for (int my = window.min_y; my < window.max_y; ++my) {
        const std::uint8_t* row = map.data() + map.index(static_cast<unsigned>(window.min_x), static_cast<unsigned>(my));
        float* out = f_.data() + static_cast<std::size_t>(my - window.min_y) * static_cast<std::size_t>(w);
        for (int i = 0; i < w; ++i) {
            const bool obstacle = row[i] == costmap::cost::lethal || (unknown_is_obstacle && row[i] == costmap::cost::unknown);
            out[i] = obstacle ? 0.0f : kFar;
            any = any || obstacle;
        }
    }
    if (!any) {
        std::fill(d2_.begin(), d2_.end(), kFar);
        return;
    }
    // Columns (stride w) from f_ into d2_, then rows (stride 1) from d2_ back into f_, then swap.
    for (int x = 0; x < w; ++x) transform_1d(f_.data() + x, d2_.data() + x, h, v_.data(), z_.data(), static_cast<std::size_t>(w));
    for (int y = 0; y < h; ++y) {
        const std::size_t o = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        transform_1d(d2_.data() + o, f_.data() + o, w, v_.data(), z_.data(), 1);
    }
    d2_.swap(f_);
}

}  // namespace emonav::planning::detail
