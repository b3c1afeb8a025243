// Cluster labelling, grouped folds and binary metrics (see leg_dataset.hpp).
#include "emonav/perception/leg_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>

namespace emonav::perception {

ClusterLabel label_cluster(const std::vector<std::int8_t>& beam_labels, const Segmentation& seg, std::size_t k) {
    require(k < seg.clusters.size(), "label_cluster", "cluster", k, "out of range");
    require(beam_labels.size() >= seg.valid.size(), "label_cluster", "labels.size()", beam_labels.size(),
            "shorter than the scan");
    const Cluster& c = seg.clusters[k];
    std::size_t ones = 0, zeros = 0, valid = 0;
    for (std::uint32_t m = 0; m < c.count; ++m) {
        const std::uint32_t b = seg.beams[c.begin + m];
        if (!seg.valid[b]) continue;
        ++valid;
        if (beam_labels[b] == kBeamLeg) ++ones;
        else if (beam_labels[b] == kBeamNotLeg) ++zeros;
    }
    if (valid == 0) return ClusterLabel::ignored;
    if (2 * ones >= valid) return ClusterLabel::positive;
    if (ones == 0 && 2 * zeros >= valid) return ClusterLabel::negative;
    return ClusterLabel::ignored;
}

void extract_leg_samples(const std::vector<LabelledScan>& scans, const SegmentationParams& params, LegSamples& out) {
    Segmenter segmenter(params);
    LegFeatureExtractor extractor;
    Segmentation seg;
    float f[kLegFeatureCount];
    out.set.dims = kLegFeatureCount;
    for (std::size_t s = 0; s < scans.size(); ++s) {
        const auto& ls = scans[s];
        require(ls.labels.size() == ls.scan.ranges.size(), "extract_leg_samples", "labels.size()", ls.labels.size(),
                "must equal the number of beams of scan " + std::to_string(s));
        segmenter.segment(ls.scan, seg);
        for (std::size_t k = 0; k < seg.clusters.size(); ++k) {
            const ClusterLabel label = label_cluster(ls.labels, seg, k);
            if (label == ClusterLabel::ignored) {
                ++out.ignored;
                continue;
            }
            extractor.compute(ls.scan, seg, k, f);
            out.set.add(f, label == ClusterLabel::positive ? 1 : 0);
            out.scan.push_back(static_cast<std::uint32_t>(s));
        }
    }
}

std::vector<int> grouped_folds(const std::vector<LabelledScan>& scans, int folds) {
    require(folds >= 2, "grouped_folds", "folds", folds, "must be >= 2");
    // Recordings in order of first appearance, with their class.
    std::map<std::string, std::size_t> index;
    std::vector<std::string> names;
    std::vector<bool> positive;
    std::vector<std::size_t> of_scan(scans.size());
    for (std::size_t s = 0; s < scans.size(); ++s) {
        auto [it, inserted] = index.emplace(scans[s].file, names.size());
        if (inserted) {
            names.push_back(scans[s].file);
            positive.push_back(false);
        }
        of_scan[s] = it->second;
        if (std::find(scans[s].labels.begin(), scans[s].labels.end(), kBeamLeg) != scans[s].labels.end())
            positive[it->second] = true;
    }
    std::vector<int> fold_of_file(names.size(), -1);
    std::vector<bool> blocked(names.size(), false);
    for (bool cls : {true, false}) {
        std::vector<std::size_t> files;
        for (std::size_t g = 0; g < names.size(); ++g)
            if (positive[g] == cls) files.push_back(g);
        if (files.size() >= static_cast<std::size_t>(folds)) {
            for (std::size_t j = 0; j < files.size(); ++j) fold_of_file[files[j]] = static_cast<int>(j % folds);
        } else {
            for (std::size_t g : files) blocked[g] = true;
        }
    }
    std::vector<std::size_t> rows_in_file(names.size(), 0), seen(names.size(), 0);
    for (std::size_t s = 0; s < scans.size(); ++s) ++rows_in_file[of_scan[s]];
    std::vector<int> out(scans.size());
    for (std::size_t s = 0; s < scans.size(); ++s) {
        const std::size_t g = of_scan[s];
        if (blocked[g]) {
            out[s] = static_cast<int>(seen[g] * static_cast<std::size_t>(folds) / rows_in_file[g]);
            ++seen[g];
        } else {
            out[s] = fold_of_file[g];
        }
    }
    return out;
}

std::string BinaryMetrics::undefined() const {
    std::string names;
    const std::pair<const char*, double> all[] = {
        {"precision", precision}, {"recall", recall}, {"f1", f1}, {"auc", auc}, {"ap", ap}};
    for (const auto& [name, value] : all)
        if (std::isnan(value)) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
}

std::string BinaryMetrics::undefined_reason() const {
    const std::string names = undefined();
    if (names.empty()) return "";
    std::string why = std::to_string(clusters) + " clusters, " + std::to_string(positives) + " positive, " +
                      std::to_string(true_positives + false_positives) + " predicted positive";
    if (clusters == 0) why += " (no clusters: nothing to score)";
    else if (positives == 0) why += " (no leg clusters: recall, f1, auc and ap need one)";
    else if (positives == clusters) why += " (no other clusters: auc needs one)";
    else why += " (nothing scored above the threshold: precision and f1 need it)";
    return why + "; undefined: " + names;
}

BinaryMetrics evaluate_binary(const std::vector<float>& p, const std::vector<std::uint8_t>& y, double threshold) {
    require(p.size() == y.size(), "evaluate_binary", "p.size()", p.size(), "must equal y.size()");
    BinaryMetrics m;
    m.threshold = threshold;
    m.clusters = p.size();
    for (std::size_t i = 0; i < y.size(); ++i) {
        require(y[i] <= 1, "evaluate_binary", "y", static_cast<int>(y[i]), "labels must be 0 or 1");
        m.positives += y[i];
        if (p[i] > threshold) {
            if (y[i]) ++m.true_positives;
            else ++m.false_positives;
        }
    }
    constexpr double undefined = std::numeric_limits<double>::quiet_NaN();
    const std::size_t predicted = m.true_positives + m.false_positives;
    m.precision = predicted ? static_cast<double>(m.true_positives) / static_cast<double>(predicted) : undefined;
    m.recall = m.positives ? static_cast<double>(m.true_positives) / static_cast<double>(m.positives) : undefined;
    if (std::isnan(m.precision) || std::isnan(m.recall)) m.f1 = undefined;
    else m.f1 = (m.precision + m.recall) > 0.0 ? 2.0 * m.precision * m.recall / (m.precision + m.recall) : 0.0;

    const std::size_t negatives = m.clusters - m.positives;
    if (m.positives == 0 || negatives == 0) {
        m.auc = undefined;                         // a ranking needs both classes
        m.ap = m.positives ? 1.0 : undefined;      // every positive ranks at precision 1
        return m;
    }
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] > p[b]; });
    // Walk groups of tied scores from the highest: AUC by the Mann-Whitney statistic, AP by sklearn's step sum.
    double auc_sum = 0.0;  // pairs (pos, neg) with pos ranked above neg, ties 1/2
    double ap = 0.0;
    std::size_t tp = 0, fp = 0;
    double prev_recall = 0.0;
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        std::size_t gp = 0, gn = 0;
        while (j < order.size() && p[order[j]] == p[order[i]]) {
            (y[order[j]] ? gp : gn) += 1;
            ++j;
        }
        auc_sum += static_cast<double>(gp) * (static_cast<double>(negatives - fp - gn) + 0.5 * static_cast<double>(gn));
        tp += gp;
        fp += gn;
        const double recall = static_cast<double>(tp) / static_cast<double>(m.positives);
        const double precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
        ap += (recall - prev_recall) * precision;
        prev_recall = recall;
        i = j;
    }
    m.auc = auc_sum / (static_cast<double>(m.positives) * static_cast<double>(negatives));
    m.ap = ap;
    return m;
}

}  // namespace emonav::perception
