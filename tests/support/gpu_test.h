// A GoogleTest fixture with a lavapipe context and the validation layer on: any
// validation message during the test fails it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/context.h"

namespace facetray::testing {

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override {
        gpu::ContextOptions options;
        options.validation = true;
        options.preferCpu = true;
        options.onValidationMessage = [this](const std::string& message) { messages_.push_back(message); };
        context_ = std::make_unique<gpu::Context>(options);
    }
    void TearDown() override {
        context_.reset();
        for (const std::string& m : messages_) ADD_FAILURE() << "validation: " << m;
    }
    gpu::Context& context() { return *context_; }

private:
    std::vector<std::string> messages_;
    std::unique_ptr<gpu::Context> context_;
};

}  // namespace facetray::testing
