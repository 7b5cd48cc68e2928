// A small table the line tests share: columns "a" and "b", one time step.
#pragma once

#include <utility>
#include <vector>

#include "lines/table.h"

namespace facetray::lines::fixtures {

inline Table twoColumns(std::vector<float> a, std::vector<float> b) {
    Table t;
    t.source = "test";
    t.names = {"a", "b"};
    t.rows = t.items = a.size();
    t.columns = {std::move(a), std::move(b)};
    return t;
}

}  // namespace facetray::lines::fixtures
