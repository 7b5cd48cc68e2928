#include "volume/doi_evaluation_pass.h"

#include <cstring>

#include <glm/glm.hpp>

#include "gpu/memory.h"

namespace facetray::volume {

namespace {

struct EncodedCriterion {
    glm::vec4 brush;
    glm::uvec4 info;
};
static_assert(sizeof(EncodedCriterion) == 32);

}  // namespace

DoiEvaluationPipeline::DoiEvaluationPipeline(gpu::Context& context)
    : pipeline_(context, {"doi_evaluate.comp",
                          {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer},
                          2 * sizeof(glm::uvec4)}) {}

std::vector<std::byte> encodeCriteria(const doi::FeatureSet& set, const std::optional<doi::ViewCriterion>& view) {
    std::vector<EncodedCriterion> encoded;
    for (uint32_t f = 0; f < set.features.size(); ++f)
        for (uint32_t k = 0; k < set.features[f].criteria.size(); ++k) {
            const doi::RangeBrush& b = set.features[f].criteria[k].brush;
            encoded.push_back({glm::vec4(b.innerLo, b.innerHi, b.outerLo, b.outerHi),
                               glm::uvec4(f, b.inverted ? 1u : 0u, doi::ownsCriterion(view, f, k) ? 1u : 0u, 0u)});
        }
    std::vector<std::byte> bytes(encoded.size() * sizeof(EncodedCriterion));
    std::memcpy(bytes.data(), encoded.data(), bytes.size());
    return bytes;
}

graph::ResourceHandle addDoiEvaluation(graph::FrameGraph& graph, const DoiEvaluationPipeline& pipeline,
                                       const doi::FeatureSet& set, graph::ResourceHandle columns,
                                       graph::ResourceHandle criteria, graph::ResourceHandle doi, uint32_t items,
                                       const std::optional<doi::ViewCriterion>& view, bool viewOutputs) {
    const glm::uvec4 counts[2] = {
        glm::uvec4(items, uint32_t(set.criterionCount()), uint32_t(set.andNorm), uint32_t(set.orNorm)),
        glm::uvec4(viewOutputs ? 3u : 1u, view ? view->feature : 0u, view ? 1u : 0u, 0u)};
    graph.addPass(
        "doi_evaluate",
        [&](graph::PassBuilder& b) {
            b.read(columns);
            b.read(criteria);
            doi = b.write(doi);
        },
        [&pipeline, columns, criteria, doi, counts](graph::PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.buffer(columns), ctx.buffer(criteria), ctx.buffer(doi)};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, counts, gpu::groupCount(counts[0].x, 64));
        });
    return doi;
}

namespace {

// doi_s per item, followed for a view by doi_d and doi_c.
std::vector<float> evaluateOnDevice(gpu::Context& context, const doi::FeatureSet& set, std::span<const std::vector<float>> columns,
                                    const std::optional<doi::ViewCriterion>& view, bool viewOutputs) {
    const size_t items = doi::checkColumns(set, columns);
    if (view) doi::validateView(set, *view);
    if (items == 0) return {};
    std::vector<float> packed;
    packed.reserve(items * columns.size());
    for (const auto& c : columns) packed.insert(packed.end(), c.begin(), c.end());
    const std::vector<std::byte> criteria = encodeCriteria(set, view);
    gpu::Buffer columnBuffer(context, packed.size() * sizeof(float));
    columnBuffer.upload(std::span<const float>(packed));
    gpu::Buffer criteriaBuffer(context, criteria.size());
    criteriaBuffer.upload(criteria.data(), criteria.size());
    gpu::Buffer doiBuffer(context, (viewOutputs ? 3 : 1) * items * sizeof(float));

    DoiEvaluationPipeline pipeline(context);
    graph::FrameGraph graph;
    const graph::ResourceHandle doi =
        addDoiEvaluation(graph, pipeline, set, graph.importBuffer("doi_columns", columnBuffer),
                         graph.importBuffer("doi_criteria", criteriaBuffer), graph.importBuffer("doi", doiBuffer),
                         uint32_t(items), view, viewOutputs);
    graph.markOutput(doi);
    graph::ResourcePool pool(context);
    graph.execute(context, pool, {.timestamps = false});
    return doiBuffer.download<float>();
}

}  // namespace

std::vector<float> evaluateDoiOnDevice(gpu::Context& context, const doi::FeatureSet& set,
                                       std::span<const std::vector<float>> columns) {
    return evaluateOnDevice(context, set, columns, std::nullopt, false);
}

doi::ViewDoi evaluateViewDoiOnDevice(gpu::Context& context, const doi::FeatureSet& set,
                                     std::span<const std::vector<float>> columns, const std::optional<doi::ViewCriterion>& view) {
    const std::vector<float> all = evaluateOnDevice(context, set, columns, view, true);
    const size_t items = all.size() / 3;
    auto part = [&](size_t k) { return std::vector<float>(all.begin() + k * items, all.begin() + (k + 1) * items); };
    return {part(2), part(1), part(0)};
}

}  // namespace facetray::volume
