#include "lines/binning.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/parallel_for.h"

namespace facetray::lines {

namespace {

inline uint32_t binOf(float u, uint32_t bins) {
    const float clamped = std::clamp(u, 0.0f, 1.0f);
    return std::min(bins - 1, uint32_t(clamped * float(bins)));
}

inline float binCentre(uint32_t bin, uint32_t bins) { return (float(bin) + 0.5f) / float(bins); }

inline DoiTriple doiAt(const DoiTriple* doi, size_t item) { return doi ? doi[item] : DoiTriple(); }

// With at most kMaxBins bins no key of four 16-bit bin indices has all bits set.
constexpr uint64_t kEmpty = ~uint64_t(0);

// Phase-space groups: the four end coordinates quantised to 16 bits each form one key,
// counted in an open-addressing hash table (linear probing). The table's slot order depends
// only on the keys, so the output order is deterministic. The table is kept from group to
// group (and left empty), so that its pages are touched once.
struct FreeBinSlot {
    uint64_t key = kEmpty;
    uint32_t count = 0;
    DoiTriple doi0, doi1;
};

void binFreeGroup(const SegmentGroup& g, uint32_t bins, std::vector<FreeBinSlot>& table, std::vector<WeightedSegment>& out,
                  BinningStats& stats) {
    using Slot = FreeBinSlot;
    size_t capacity = 16;
    int capacityBits = 4;
    while (capacity < 2 * g.items) capacity *= 2, ++capacityBits;
    if (table.size() < capacity) table.assign(capacity, Slot{});
    const size_t mask = capacity - 1;
    for (size_t i = 0; i < g.items; ++i) {
        const float c[4] = {g.x0.at(i), g.y0.at(i), g.x1.at(i), g.y1.at(i)};
        if (!(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && std::isfinite(c[3]))) continue;
        uint64_t key = 0;
        for (float v : c) key = (key << 16) | binOf(v, bins);
        // Fibonacci hashing: the top bits of the product depend on every bit of the key.
        size_t slot = size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - capacityBits));
        while (table[slot].key != kEmpty && table[slot].key != key) slot = (slot + 1) & mask;
        Slot& s = table[slot];
        s.key = key;
        ++s.count;
        s.doi0 += doiAt(g.doi0, i);
        s.doi1 += doiAt(g.doi1, i);
        ++stats.inputSegments;
    }
    for (size_t slot = 0; slot < capacity; ++slot) {
        const Slot s = table[slot];
        if (s.key == kEmpty) continue;
        table[slot] = Slot{};
        auto coordinate = [&](int index, const PlotCoordinate& pc) {
            return pc.varies() ? binCentre(uint32_t(s.key >> (16 * (3 - index))) & 0xFFFFu, bins) : pc.constant;
        };
        const float n = float(s.count);
        out.push_back({coordinate(0, g.x0), coordinate(1, g.y0), coordinate(2, g.x1), coordinate(3, g.y1), n, s.doi0 * (1.0f / n),
                       s.doi1 * (1.0f / n), 0.5f / float(bins)});
    }
}

}  // namespace

Binmap binAxisPair(const SegmentGroup& g, uint32_t bins) {
    if (g.x0.varies() || g.x1.varies()) throw std::invalid_argument("binAxisPair: the group's x varies");
    if (bins == 0 || bins > kMaxBins) throw std::invalid_argument("binAxisPair: bins must lie in [1, 4096]");
    const size_t cells = size_t(bins) * bins;
    // One binmap per thread, summed at the end: integer counts make the sum exact.
    const size_t ranges = mesh::parallelRanges(g.items, 1 << 18);
    std::vector<Binmap> partial(ranges);
    mesh::parallelFor(
        g.items,
        [&](size_t begin, size_t end, size_t range) {
            Binmap& m = partial[range];
            m.counts.assign(cells, 0);
            m.doiSum0.assign(g.doi0 ? cells : 0, DoiTriple());
            m.doiSum1.assign(g.doi1 ? cells : 0, DoiTriple());
            for (size_t i = begin; i < end; ++i) {
                const float a = g.y0.at(i), b = g.y1.at(i);
                if (!(std::isfinite(a) && std::isfinite(b))) continue;
                const size_t cell = size_t(binOf(b, bins)) * bins + binOf(a, bins);
                ++m.counts[cell];
                if (g.doi0) m.doiSum0[cell] += g.doi0[i];
                if (g.doi1) m.doiSum1[cell] += g.doi1[i];
            }
        },
        1 << 18);
    Binmap map = std::move(partial[0]);
    map.bins = bins;
    for (size_t r = 1; r < ranges; ++r)
        for (size_t c = 0; c < cells; ++c) {
            map.counts[c] += partial[r].counts[c];
            if (g.doi0) map.doiSum0[c] += partial[r].doiSum0[c];
            if (g.doi1) map.doiSum1[c] += partial[r].doiSum1[c];
        }
    return map;
}

std::vector<WeightedSegment> binSegments(const std::vector<SegmentGroup>& groups, uint32_t bins, BinningStats* stats) {
    if (bins == 0 || bins > kMaxBins) throw std::invalid_argument("binSegments: bins must lie in [1, 4096]");
    // Phase-space groups bin on all threads, a contiguous run of groups each with its own
    // table; their lines join the output in group order.
    std::vector<size_t> freeGroups;
    for (size_t k = 0; k < groups.size(); ++k)
        if (groups[k].x0.varies() || groups[k].x1.varies()) freeGroups.push_back(k);
    std::vector<std::vector<WeightedSegment>> freeLines(freeGroups.size());
    std::vector<BinningStats> freeStats(freeGroups.size());
    mesh::parallelFor(
        freeGroups.size(),
        [&](size_t begin, size_t end, size_t) {
            std::vector<FreeBinSlot> table;
            for (size_t k = begin; k < end; ++k) binFreeGroup(groups[freeGroups[k]], bins, table, freeLines[k], freeStats[k]);
        },
        1);
    BinningStats local;
    std::vector<WeightedSegment> out;
    size_t nextFree = 0;
    for (const SegmentGroup& g : groups) {
        if (g.x0.varies() || g.x1.varies()) {
            out.insert(out.end(), freeLines[nextFree].begin(), freeLines[nextFree].end());
            local.inputSegments += freeStats[nextFree++].inputSegments;
            continue;
        }
        const Binmap map = binAxisPair(g, bins);
        for (uint32_t j = 0; j < bins; ++j)
            for (uint32_t i = 0; i < bins; ++i) {
                const size_t cell = size_t(j) * bins + i;
                const uint32_t n = map.counts[cell];
                if (n == 0) continue;
                local.inputSegments += n;
                const DoiTriple doi0 = g.doi0 ? map.doiSum0[cell] * (1.0f / float(n)) : DoiTriple();
                const DoiTriple doi1 = g.doi1 ? map.doiSum1[cell] * (1.0f / float(n)) : DoiTriple();
                out.push_back({g.x0.constant, binCentre(i, bins), g.x1.constant, binCentre(j, bins), float(n), doi0, doi1,
                               0.5f / float(bins)});
            }
    }
    local.outputSegments = out.size();
    if (stats) *stats = local;
    return out;
}

std::vector<WeightedSegment> exactSegments(const std::vector<SegmentGroup>& groups) {
    std::vector<WeightedSegment> out;
    for (const SegmentGroup& g : groups)
        for (size_t i = 0; i < g.items; ++i) {
            const WeightedSegment s{g.x0.at(i), g.y0.at(i), g.x1.at(i), g.y1.at(i), 1.0f, doiAt(g.doi0, i), doiAt(g.doi1, i)};
            if (std::isfinite(s.x0) && std::isfinite(s.y0) && std::isfinite(s.x1) && std::isfinite(s.y1)) out.push_back(s);
        }
    return out;
}

std::vector<WeightedSegment> toPixels(std::vector<WeightedSegment> segments, const PlotFrame& frame) {
    const float w = float(frame.width) - 2.0f * frame.margin, h = float(frame.height) - 2.0f * frame.margin;
    for (WeightedSegment& s : segments) {
        s.x0 = frame.margin + s.x0 * w;
        s.x1 = frame.margin + s.x1 * w;
        s.y0 = frame.margin + (1.0f - s.y0) * h;
        s.y1 = frame.margin + (1.0f - s.y1) * h;
        s.spread *= h;
    }
    return segments;
}

}  // namespace facetray::lines
