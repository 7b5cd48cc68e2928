#include <numeric>

#include <gtest/gtest.h>

#include "gpu/compute_pipeline.h"
#include "graph/frame_graph.h"
#include "support/gpu_test.h"

namespace facetray::graph {
namespace {

void noop(PassContext&) {}

std::vector<std::string> orderedNames(const FrameGraph& graph, const CompiledGraph& compiled) {
    std::vector<std::string> names;
    for (uint32_t p : compiled.order) names.push_back(graph.passName(p));
    return names;
}

TEST(FrameGraphCompile, ChainRunsInDataOrderWhateverTheDeclarationOrder) {
    FrameGraph graph;
    auto a = graph.createBuffer("a", {64});
    auto b = graph.createBuffer("b", {64});
    auto c = graph.createBuffer("c", {64});
    // Declared last-first: the graph must still run produce-a, then b, then c.
    graph.addPass("make-c", [&](PassBuilder& p) { p.read(b); p.write(c); }, noop);
    graph.addPass("make-b", [&](PassBuilder& p) { p.read(a); p.write(b); }, noop);
    graph.addPass("make-a", [&](PassBuilder& p) { p.write(a); }, noop);
    graph.markOutput(c);
    const auto& compiled = graph.compile();
    EXPECT_EQ(orderedNames(graph, compiled), (std::vector<std::string>{"make-a", "make-b", "make-c"}));
    EXPECT_FALSE(compiled.barrierBefore[0]);
    EXPECT_TRUE(compiled.barrierBefore[1]);
    EXPECT_TRUE(compiled.barrierBefore[2]);
}

TEST(FrameGraphCompile, UnreadPassIsCulled) {
    FrameGraph graph;
    auto used = graph.createBuffer("used", {16});
    auto unused = graph.createBuffer("unused", {16});
    graph.addPass("needed", [&](PassBuilder& p) { p.write(used); }, noop);
    graph.addPass("nobody-reads-me", [&](PassBuilder& p) { p.write(unused); }, noop);
    graph.markOutput(used);
    const auto& compiled = graph.compile();
    EXPECT_EQ(orderedNames(graph, compiled), std::vector<std::string>{"needed"});
    EXPECT_TRUE(compiled.culled[1]);
}

TEST(FrameGraphCompile, SideEffectPassIsKept) {
    FrameGraph graph;
    auto scratch = graph.createBuffer("scratch", {16});
    graph.addPass("readback", [&](PassBuilder& p) { p.write(scratch); p.sideEffect(); }, noop);
    EXPECT_EQ(graph.compile().order.size(), 1u);
}

TEST(FrameGraphCompile, CycleIsRefusedNamingThePasses) {
    FrameGraph graph;
    auto x = graph.createBuffer("x", {16});
    auto y = graph.createBuffer("y", {16});
    graph.addPass("A", [&](PassBuilder& p) { p.read(y); p.write(x); }, noop);
    graph.addPass("B", [&](PassBuilder& p) { p.read(x); p.write(y); }, noop);
    graph.markOutput(x);
    try {
        graph.compile();
        FAIL() << "a cycle compiled";
    } catch (const GraphError& e) {
        std::string message = e.what();
        EXPECT_NE(message.find("cycle"), std::string::npos) << message;
        EXPECT_NE(message.find("'A'"), std::string::npos) << message;
        EXPECT_NE(message.find("'B'"), std::string::npos) << message;
    }
}

TEST(FrameGraphCompile, SecondWriterIsRefused) {
    FrameGraph graph;
    auto x = graph.createBuffer("x", {16});
    graph.addPass("first", [&](PassBuilder& p) { p.write(x); }, noop);
    EXPECT_THROW(graph.addPass("second", [&](PassBuilder& p) { p.write(x); }, noop), GraphError);
}

TEST(FrameGraphCompile, ModifyOrdersOtherReadersOfTheOldVersionFirst) {
    FrameGraph graph;
    auto accum = graph.createBuffer("accum", {16});
    auto copy = graph.createBuffer("copy", {16});
    graph.addPass("clear", [&](PassBuilder& p) { accum = p.write(accum); }, noop);
    auto before = accum;
    graph.addPass("composite", [&](PassBuilder& p) { accum = p.modify(accum); }, noop);
    graph.addPass("snapshot", [&](PassBuilder& p) { p.read(before); p.write(copy); }, noop);
    graph.markOutput(accum);
    graph.markOutput(copy);
    auto names = orderedNames(graph, graph.compile());
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names[0], "clear");
    EXPECT_EQ(names[1], "snapshot");  // reads the cleared version, so it runs before the overwrite
    EXPECT_EQ(names[2], "composite");
}

// Three equal transient buffers a -> b -> c, each written by its own pass.
struct TransientChain {
    FrameGraph graph;
    ResourceHandle a, b, c;
    TransientChain() {
        a = graph.createBuffer("a", {256});
        b = graph.createBuffer("b", {256});
        c = graph.createBuffer("c", {256});
        graph.addPass("pa", [&](PassBuilder& p) { p.write(a); }, noop);
        graph.addPass("pb", [&](PassBuilder& p) { p.read(a); p.write(b); }, noop);
        graph.addPass("pc", [&](PassBuilder& p) { p.read(b); p.write(c); }, noop);
    }
};

TEST(FrameGraphCompile, TransientsWithDisjointLifetimesShareAnAllocation) {
    TransientChain chain;
    FrameGraph& graph = chain.graph;
    graph.markOutput(chain.c);
    const auto& aliased = graph.compile(true);
    EXPECT_EQ(aliased.transientSlots, 2u);  // a is dead once pb ran, so c takes its memory
    EXPECT_EQ(aliased.physicalSlot[0], aliased.physicalSlot[2]);
    EXPECT_NE(aliased.physicalSlot[0], aliased.physicalSlot[1]);
    EXPECT_EQ(graph.compile(false).transientSlots, 3u);
}

TEST(FrameGraphCompile, OutputsKeepTheirMemoryToTheEndOfTheFrame) {
    TransientChain chain;
    FrameGraph& graph = chain.graph;
    graph.markOutput(chain.a);  // read back after the frame: c must not overwrite it
    graph.markOutput(chain.c);
    const auto& compiled = graph.compile(true);
    EXPECT_EQ(compiled.transientSlots, 3u);
    EXPECT_NE(compiled.physicalSlot[0], compiled.physicalSlot[2]);
}

TEST(FrameGraphCompile, DifferentDescriptionsAreNeverAliased) {
    FrameGraph graph;
    auto a = graph.createBuffer("a", {256});
    auto b = graph.createBuffer("b", {256});
    auto c = graph.createBuffer("c", {512});
    graph.addPass("pa", [&](PassBuilder& p) { p.write(a); }, noop);
    graph.addPass("pb", [&](PassBuilder& p) { p.read(a); p.write(b); }, noop);
    graph.addPass("pc", [&](PassBuilder& p) { p.read(b); p.write(c); }, noop);
    graph.markOutput(c);
    EXPECT_EQ(graph.compile(true).transientSlots, 3u);
}

// ---- on the device ----

class FrameGraphExecute : public testing::GpuTest {
protected:
    struct Axpy {
        float a, b, c;
        uint32_t count;
    };
    static constexpr uint32_t kCount = 1000;

    void addAxpy(FrameGraph& graph, const std::string& name, ResourceHandle x, ResourceHandle y, ResourceHandle& out,
                 Axpy params) {
        graph.addPass(
            name, [&](PassBuilder& p) { p.read(x); p.read(y); out = p.write(out); },
            [this, x, y, out, params](PassContext& ctx) {
                gpu::BoundResource resources[] = {ctx.buffer(x), ctx.buffer(y), ctx.buffer(out)};
                pipeline().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(params.count, 64));
            });
    }
    gpu::Buffer uploaded(const std::vector<float>& values) {
        gpu::Buffer buffer(context(), values.size() * sizeof(float));
        buffer.upload<float>(values);
        return buffer;
    }
    gpu::ComputePipeline& pipeline() {
        if (!pipeline_)
            pipeline_ = std::make_unique<gpu::ComputePipeline>(
                context(), gpu::ComputePipelineDesc{"buffer_axpy.comp",
                                                    {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                                                     gpu::BindingType::StorageBuffer},
                                                    sizeof(Axpy)});
        return *pipeline_;
    }
    void TearDown() override {
        pipeline_.reset();
        GpuTest::TearDown();
    }
    std::unique_ptr<gpu::ComputePipeline> pipeline_;
};

TEST_F(FrameGraphExecute, ChainComputesThroughTransients) {
    std::vector<float> input(kCount);
    std::iota(input.begin(), input.end(), 0.0f);
    gpu::Buffer source = uploaded(input);
    gpu::Buffer result(context(), kCount * sizeof(float));
    {
        ResourcePool pool(context());
        FrameGraph graph;
        auto in = graph.importBuffer("input", source);
        auto t1 = graph.createBuffer("t1", {kCount * sizeof(float)});
        auto t2 = graph.createBuffer("t2", {kCount * sizeof(float)});
        auto out = graph.importBuffer("result", result);
        addAxpy(graph, "times2plus1", in, in, t1, {2, 0, 1, kCount});     // 2i + 1
        addAxpy(graph, "times3", t1, t1, t2, {3, 0, 0, kCount});           // 6i + 3
        addAxpy(graph, "minus-input", t2, in, out, {1, -1, 0, kCount});    // 5i + 3
        auto timing = graph.execute(context(), pool).passes;
        ASSERT_EQ(timing.size(), 3u);
        EXPECT_EQ(timing[0].name, "times2plus1");
        for (const auto& t : timing) EXPECT_GE(t.gpuMs, 0.0);
    }
    auto values = result.download<float>();
    for (uint32_t i = 0; i < kCount; ++i) ASSERT_FLOAT_EQ(values[i], 5.0f * i + 3.0f) << i;
}

TEST_F(FrameGraphExecute, DiamondJoinsBothBranches) {
    std::vector<float> input(kCount, 1.0f);
    for (uint32_t i = 0; i < kCount; ++i) input[i] = float(i % 17);
    gpu::Buffer source = uploaded(input);
    gpu::Buffer result(context(), kCount * sizeof(float));
    {
        ResourcePool pool(context());
        FrameGraph graph;
        auto in = graph.importBuffer("input", source);
        auto top = graph.createBuffer("top", {kCount * sizeof(float)});
        auto left = graph.createBuffer("left", {kCount * sizeof(float)});
        auto right = graph.createBuffer("right", {kCount * sizeof(float)});
        auto out = graph.importBuffer("result", result);
        // Declared out of order on purpose.
        addAxpy(graph, "join", left, right, out, {1, 1, 0, kCount});      // 2v + 1 + 3v - 2 = 5v - 1
        addAxpy(graph, "left", top, top, left, {2, 0, 1, kCount});        // 2v + 1
        addAxpy(graph, "right", top, top, right, {3, 0, -2, kCount});     // 3v - 2
        addAxpy(graph, "top", in, in, top, {0.5f, 0.5f, 0, kCount});      // v
        graph.execute(context(), pool);
    }
    auto values = result.download<float>();
    for (uint32_t i = 0; i < kCount; ++i) ASSERT_FLOAT_EQ(values[i], 5.0f * input[i] - 1.0f) << i;
}

}  // namespace
}  // namespace facetray::graph
