// The degree of interest on the GPU: the feature definition tree of doi/feature_tree.h,
// encoded as a list of criteria in feature order, evaluated for every data item by
// shaders/comp/doi_evaluate.comp. evaluateDoi (plain C++) is its specification.
#pragma once

#include <span>
#include <vector>

#include "doi/feature_tree.h"
#include "doi/view_doi.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "graph/frame_graph.h"

namespace facetray::volume {

class DoiEvaluationPipeline {
public:
    explicit DoiEvaluationPipeline(gpu::Context& context);
    const gpu::ComputePipeline& pipeline() const { return pipeline_; }

private:
    gpu::ComputePipeline pipeline_;
};

// "doi_evaluate": doi[i] from columns (criterion k's value of item i at k * items + i) and the
// encoded criteria (encodeCriteria). For a view (`viewOutputs`) doi holds 3 items values:
// doi_s, then doi_d, then doi_c (evaluateViewDoi).
graph::ResourceHandle addDoiEvaluation(graph::FrameGraph& graph, const DoiEvaluationPipeline& pipeline,
                                       const doi::FeatureSet& set, graph::ResourceHandle columns,
                                       graph::ResourceHandle criteria, graph::ResourceHandle doi, uint32_t items,
                                       const std::optional<doi::ViewCriterion>& view = std::nullopt, bool viewOutputs = false);

// The criteria as the shader reads them: per criterion (inner lo, inner hi, outer lo, outer
// hi) and (feature index, inverted, owned by the view, 0), 32 bytes.
std::vector<std::byte> encodeCriteria(const doi::FeatureSet& set, const std::optional<doi::ViewCriterion>& view = std::nullopt);

// Uploads the columns, evaluates them in one frame graph and returns the DOI per item: what
// evaluateDoi returns, computed on the device. Throws std::invalid_argument as evaluateDoi.
std::vector<float> evaluateDoiOnDevice(gpu::Context& context, const doi::FeatureSet& set,
                                       std::span<const std::vector<float>> columns);

// The same for a view: what evaluateViewDoi returns, computed on the device.
doi::ViewDoi evaluateViewDoiOnDevice(gpu::Context& context, const doi::FeatureSet& set,
                                     std::span<const std::vector<float>> columns, const std::optional<doi::ViewCriterion>& view);

}  // namespace facetray::volume
