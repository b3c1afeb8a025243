#pragma once
/// \file
/// Minimum-cost assignment on a small dense cost matrix (Hungarian method with potentials, O(n^2 m)).
/// Internal to emonav::perception (used by PeopleTracker); holds scratch buffers to avoid allocation.

#include <cstddef>
#include <limits>
#include <vector>

namespace emonav::perception::detail {

/// Solves min sum cost(i, assignment[i]) over injective assignments of the rows into the columns (or of the
/// columns into the rows when rows > cols). Not thread-safe (scratch buffers).
class Hungarian {
public:
    /// Reserves the scratch buffers for problems of up to `rows` x `cols`, so that solving them does not
    /// allocate.
    void reserve(std::size_t rows, std::size_t cols) {
        const std::size_t m = (rows > cols ? rows : cols) + 1;
        for (auto* v : {&u_, &v_, &minv_}) v->reserve(m);
        for (auto* v : {&p_, &way_}) v->reserve(m);
        used_.reserve(m);
    }

    /// `cost` is row-major rows x cols, finite. Writes one column index per row into `row_to_col`, -1 for
    /// the rows left unassigned when rows > cols. Returns the total cost of the assignment.
    double solve(const std::vector<double>& cost, std::size_t rows, std::size_t cols, std::vector<int>& row_to_col) {
        row_to_col.assign(rows, -1);
        if (rows == 0 || cols == 0) return 0.0;
        const bool transpose = rows > cols;
        const std::size_t n = transpose ? cols : rows;  // n <= m
        const std::size_t m = transpose ? rows : cols;
        auto c = [&](std::size_t i, std::size_t j) { return transpose ? cost[j * cols + i] : cost[i * cols + j]; };
        const double inf = std::numeric_limits<double>::infinity();
        u_.assign(n + 1, 0.0);
        v_.assign(m + 1, 0.0);
        p_.assign(m + 1, 0);
        way_.assign(m + 1, 0);
        for (std::size_t i = 1; i <= n; ++i) {
            p_[0] = i;
            std::size_t j0 = 0;
            minv_.assign(m + 1, inf);
            used_.assign(m + 1, 0);
            do {
                used_[j0] = 1;
                const std::size_t i0 = p_[j0];
                double delta = inf;
                std::size_t j1 = 0;
                for (std::size_t j = 1; j <= m; ++j) {
                    if (used_[j]) continue;
                    const double cur = c(i0 - 1, j - 1) - u_[i0] - v_[j];
                    if (cur < minv_[j]) {
                        minv_[j] = cur;
                        way_[j] = j0;
                    }
                    if (minv_[j] < delta) {
                        delta = minv_[j];
                        j1 = j;
                    }
                }
                for (std::size_t j = 0; j <= m; ++j) {
                    if (used_[j]) {
                        u_[p_[j]] += delta;
                        v_[j] -= delta;
                    } else {
                        minv_[j] -= delta;
                    }
                }
                j0 = j1;
            } while (p_[j0] != 0);
            do {
                const std::size_t j1 = way_[j0];
                p_[j0] = p_[j1];
                j0 = j1;
            } while (j0 != 0);
        }
        double total = 0.0;
        for (std::size_t j = 1; j <= m; ++j) {
            if (p_[j] == 0) continue;
            const std::size_t i = p_[j] - 1;
            if (transpose) row_to_col[j - 1] = static_cast<int>(i);
            else row_to_col[i] = static_cast<int>(j - 1);
            total += c(i, j - 1);
        }
        return total;
    }

private:
    std::vector<double> u_, v_, minv_;
    std::vector<std::size_t> p_, way_;
    std::vector<char> used_;
};

}  // namespace emonav::perception::detail
