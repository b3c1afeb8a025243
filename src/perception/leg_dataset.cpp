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

LabelledScan decimate_scan(const LabelledScan& scan, int keep_every, int offset) {
    require(keep_every >= 1, "decimate_scan", "keep_every", keep_every, "must be >= 1");
    require(offset >= 0 && offset < keep_every, "decimate_scan", "offset", offset, "must lie in [0, keep_every)");
    require(scan.labels.size() == scan.scan.ranges.size(), "decimate_scan", "labels.size()", scan.labels.size(),
            "must equal the number of beams");
    const std::size_t k = static_cast<std::size_t>(keep_every), o = static_cast<std::size_t>(offset);
    require(scan.scan.ranges.size() > o + k, "decimate_scan", "beams", scan.scan.ranges.size(),
            "too few to keep two beams");
    LabelledScan out = scan;
    out.scan.ranges.clear();
    out.scan.intensities.clear();
    out.labels.clear();
    for (std::size_t i = o; i < scan.scan.ranges.size(); i += k) {
        out.scan.ranges.push_back(scan.scan.ranges[i]);
        if (!scan.scan.intensities.empty()) out.scan.intensities.push_back(scan.scan.intensities[i]);
        out.labels.push_back(scan.labels[i]);
    }
    out.scan.angle_min = scan.scan.angle(o);
    out.scan.angle_increment = scan.scan.angle_increment * static_cast<double>(k);
    out.scan.time_increment = scan.scan.time_increment * static_cast<double>(k);
    return out;
}

std::string recording_of(const LabelledScan& scan) { return scan.dataset + "|" + scan.file + "|" + scan.topic; }

std::string_view to_string(CvSplit split) {
    switch (split) {
        case CvSplit::recordings: return "recordings";
        case CvSplit::folds: return "folds";
        case CvSplit::datasets: return "datasets";
    }
    return "recordings";
}

CvSplit parse_cv_split(std::string_view text) {
    for (auto s : {CvSplit::recordings, CvSplit::folds, CvSplit::datasets})
        if (text == to_string(s)) return s;
    throw field_error("cross-validation split", "name", text, "expected recordings, folds or datasets");
}

CvFolds make_cv_folds(const std::vector<LabelledScan>& scans, CvSplit split, int folds) {
    // Groups (recordings or datasets) in order of first appearance, with their class.
    std::map<std::string, std::size_t> index;
    std::vector<std::string> names;
    std::vector<bool> positive;
    std::vector<std::size_t> group_of_scan(scans.size());
    for (std::size_t s = 0; s < scans.size(); ++s) {
        const std::string key = split == CvSplit::datasets ? scans[s].dataset : recording_of(scans[s]);
        auto [it, inserted] = index.emplace(key, names.size());
        if (inserted) {
            names.push_back(key);
            positive.push_back(false);
        }
        group_of_scan[s] = it->second;
        if (std::find(scans[s].labels.begin(), scans[s].labels.end(), kBeamLeg) != scans[s].labels.end())
            positive[it->second] = true;
    }
    std::vector<int> fold_of_group(names.size());
    std::size_t count = names.size();
    if (split == CvSplit::folds) {
        require(folds >= 2, "make_cv_folds", "folds", folds, "must be >= 2");
        count = static_cast<std::size_t>(folds);
        std::size_t dealt = 0;
        for (bool cls : {true, false})
            for (std::size_t g = 0; g < names.size(); ++g)
                if (positive[g] == cls) fold_of_group[g] = static_cast<int>(dealt++ % count);
    } else {
        for (std::size_t g = 0; g < names.size(); ++g) fold_of_group[g] = static_cast<int>(g);
    }
    require(count >= 2 && names.size() >= 2, "make_cv_folds", split == CvSplit::datasets ? "datasets" : "recordings",
            names.size(), "cross-validation needs at least two to hold out");
    CvFolds out;
    out.held_out.resize(count);
    for (std::size_t g = 0; g < names.size(); ++g)
        out.held_out[static_cast<std::size_t>(fold_of_group[g])].push_back(names[g]);
    out.fold_of_scan.resize(scans.size());
    for (std::size_t s = 0; s < scans.size(); ++s) out.fold_of_scan[s] = fold_of_group[group_of_scan[s]];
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

std::vector<int> grouped_folds(const std::vector<LabelledScan>& scans, int folds) {
    require(folds >= 2, "grouped_folds", "folds", folds, "must be >= 2");
    return make_cv_folds(scans, CvSplit::folds, folds).fold_of_scan;
}

BestThreshold best_f1_threshold(const std::vector<float>& p, const std::vector<std::uint8_t>& y) {
    require(p.size() == y.size(), "best_f1_threshold", "p.size()", p.size(), "must equal y.size()");
    std::size_t positives = 0;
    for (auto v : y) {
        require(v <= 1, "best_f1_threshold", "y", static_cast<int>(v), "labels must be 0 or 1");
        positives += v;
    }
    require(positives > 0, "best_f1_threshold", "positives", 0, "F1 is undefined without positives");
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] > p[b]; });
    BestThreshold best{1.0, -1.0};
    std::size_t tp = 0, predicted = 0;
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j < order.size() && p[order[j]] == p[order[i]]) {
            tp += y[order[j]];
            ++predicted;
            ++j;
        }
        // Everything scored >= p[order[i]] is predicted positive: the cut lies below this group (none
        // lies below a score of 0).
        const double hi = p[order[i]];
        if (hi <= 0.0) break;
        const double lo = j < order.size() ? static_cast<double>(p[order[j]]) : 0.0;
        const double precision = static_cast<double>(tp) / static_cast<double>(predicted);
        const double recall = static_cast<double>(tp) / static_cast<double>(positives);
        const double f1 = tp ? 2.0 * precision * recall / (precision + recall) : 0.0;
        if (f1 > best.f1) best = {0.5 * (hi + lo), f1};
        i = j;
    }
    return best;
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
        m.auc = undefined;                     // a ranking needs both classes
        m.ap = m.positives ? 1.0 : undefined;  // every positive ranks at precision 1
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
