#include "scene/scene.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/object_reader.h"

namespace facetray::scene {

namespace {

using nlohmann::json;

std::string timeName(ObjectReader& data) {
    const json& t = data.get("time");
    if (t.is_string()) return t.get<std::string>();
    if (!t.is_number()) data.fail("must be a number or a string naming a time step", "time");
    std::ostringstream out;
    out << t.get<double>();  // 500 -> "500", 0.5 -> "0.5": OpenFOAM's directory names
    return out.str();
}

DataSpec readData(ObjectReader data, const std::filesystem::path& origin) {
    DataSpec spec;
    if (!data.has("path")) data.fail("must name a 'path'");
    spec.path = data.string("path");
    if (spec.path.empty()) data.fail("must not be empty", "path");
    if (!spec.isGenerator()) {
        std::filesystem::path p(spec.path);
        if (p.is_relative() && origin.has_parent_path()) p = origin.parent_path() / p;
        spec.path = p.lexically_normal().string();
    }
    if (data.has("field")) spec.field = data.string("field");
    if (data.has("time")) spec.time = timeName(data);
    data.rejectUnknownKeys();
    return spec;
}

Camera readCamera(ObjectReader camera) {
    Camera c;
    if (camera.has("position")) c.position = camera.vec3("position");
    if (camera.has("focal_point")) c.focal_point = camera.vec3("focal_point");
    if (camera.has("up")) c.view_up = camera.vec3("up");
    if (camera.has("fov_deg")) c.view_angle_deg = float(camera.number("fov_deg"));
    if (camera.has("projection"))
        c.projection = camera.choice<Projection>(
            "projection", {{"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}});
    if (camera.has("parallel_scale")) c.parallel_scale = float(camera.number("parallel_scale"));
    camera.rejectUnknownKeys();
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        camera.fail(e.what());
    }
    return c;
}

// ParaView's "Cool to Warm" with a linear opacity ramp: the default when a scene names none.
TransferFunction defaultTransfer() {
    TransferFunction tf;
    tf.colors = {{0.0f, {0.23f, 0.299f, 0.754f}}, {0.5f, {0.865f, 0.865f, 0.865f}}, {1.0f, {0.706f, 0.016f, 0.15f}}};
    tf.opacity = {{0.0f, 0.0f}, {1.0f, 0.8f}};
    return tf;
}

TransferFunction readTransfer(ObjectReader tf, bool& rangeGiven) {
    TransferFunction t = defaultTransfer();
    if (tf.has("range")) {
        auto r = tf.numbers<2>("range");
        t.s_min = float(r[0]);
        t.s_max = float(r[1]);
        rangeGiven = true;
    }
    if (tf.has("colors")) {
        t.colors.clear();
        for (const auto& row : tf.rows("colors", 4))
            t.colors.push_back({float(row[0]), glm::vec3(float(row[1]), float(row[2]), float(row[3]))});
    }
    if (tf.has("opacity")) {
        t.opacity.clear();
        for (const auto& row : tf.rows("opacity", 2)) t.opacity.push_back({float(row[0]), float(row[1])});
    }
    if (tf.has("unit_distance")) t.unit_distance = float(tf.number("unit_distance"));
    tf.rejectUnknownKeys();
    try {
        // Without a range the field's range is filled in later; check the rest now.
        TransferFunction check = t;
        if (!rangeGiven) check.s_min = 0.0f, check.s_max = 1.0f;
        check.validate();
    } catch (const TransferFunctionError& e) {
        tf.fail(e.what());
    }
    return t;
}

float unitNumber(ObjectReader& object, const char* key) {
    const double v = object.number(key);
    if (!(v >= 0.0 && v <= 1.0)) object.fail("must lie in [0, 1]", key);
    return float(v);
}

// An RGB colour with every component in [0, 1].
glm::vec3 unitColor(ObjectReader& object, const char* key) {
    const glm::vec3 c = object.vec3(key);
    if (glm::any(glm::lessThan(c, glm::vec3(0.0f))) || glm::any(glm::greaterThan(c, glm::vec3(1.0f))))
        object.fail("must have components in [0, 1]", key);
    return c;
}

BoundarySettings readBoundary(ObjectReader boundary) {
    BoundarySettings b;
    if (boundary.has("style"))
        b.style = boundary.choice<BoundaryStyle>("style", {{"none", BoundaryStyle::None},
                                                           {"silhouette", BoundaryStyle::Silhouette},
                                                           {"shaded", BoundaryStyle::Shaded},
                                                           {"shaded_back_silhouette_front", BoundaryStyle::ShadedBackSilhouetteFront}});
    if (boundary.has("color")) b.color = unitColor(boundary, "color");
    if (boundary.has("opacity")) b.opacity = unitNumber(boundary, "opacity");
    if (boundary.has("exponent")) {
        b.exponent = float(boundary.number("exponent"));
        if (!(b.exponent > 0.0f && b.exponent <= 256.0f)) boundary.fail("must lie in (0, 256]", "exponent");
    }
    boundary.rejectUnknownKeys();
    return b;
}

// A function-similarity target: control points, comparison, distance.
doi::SimilarityTarget readSimilarity(ObjectReader s) {
    doi::SimilarityTarget target;
    const json& points = s.get("target");
    if (!points.is_array() || points.size() < 2) s.fail("must be an array of at least two [t, y] control points", "target");
    for (const json& p : points) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            s.fail("must be an array of at least two [t, y] control points", "target");
        target.points.emplace_back(p[0].get<float>(), p[1].get<float>());
    }
    try {
        doi::validate(target);
    } catch (const std::invalid_argument& e) {
        s.fail(std::string("is not a target: ") + e.what(), "target");
    }
    if (s.has("compare"))
        target.comparison = s.choice<doi::Comparison>(
            "compare", {{"raw", doi::Comparison::Raw}, {"gradient", doi::Comparison::Gradient},
                        {"mean_aligned", doi::Comparison::MeanAligned}});
    if (s.has("distance"))
        target.distance = s.choice<doi::DistanceAggregation>(
            "distance", {{"average", doi::DistanceAggregation::Average}, {"maximum", doi::DistanceAggregation::Maximum}});
    s.rejectUnknownKeys();
    return target;
}

doi::Criterion readCriterion(ObjectReader c) {
    doi::Criterion criterion;
    if (!c.has("field")) c.fail("must name a 'field'");
    criterion.field = c.string("field");
    if (c.has("time")) criterion.time = timeName(c);
    if (c.has("similarity")) {
        if (c.has("time")) c.fail("reads the field at every time step; it takes no 'time'", "similarity");
        criterion.similarity = readSimilarity(c.child("similarity"));
    }
    criterion.brush = readBrushInterval(c);
    if (c.has("inverted")) criterion.brush.inverted = c.boolean("inverted");
    c.rejectUnknownKeys();
    return criterion;
}

doi::FeatureSet readDoi(ObjectReader d) {
    doi::FeatureSet set;
    if (d.has("and")) {
        const std::string n = d.string("and");
        if (n == "min")
            set.andNorm = doi::AndNorm::Minimum;
        else if (n == "product")
            set.andNorm = doi::AndNorm::Product;
        else
            d.fail("must be \"min\" or \"product\"", "and");
    }
    if (d.has("or")) {
        const std::string n = d.string("or");
        if (n == "max")
            set.orNorm = doi::OrNorm::Maximum;
        else if (n == "probabilistic_sum")
            set.orNorm = doi::OrNorm::ProbabilisticSum;
        else
            d.fail("must be \"max\" or \"probabilistic_sum\"", "or");
    }
    if (!d.has("features")) d.fail("must list 'features', each with its 'criteria'");
    for (ObjectReader& f : d.objects("features")) {
        doi::Feature feature;
        if (!f.has("criteria")) f.fail("must list its 'criteria'");
        for (ObjectReader& c : f.objects("criteria")) feature.criteria.push_back(readCriterion(std::move(c)));
        f.rejectUnknownKeys();
        set.features.push_back(std::move(feature));
    }
    d.rejectUnknownKeys();
    return set;
}

SplatSettings readSplats(ObjectReader splats) {
    SplatSettings s;
    if (splats.has("radius_scale")) {
        s.radius_scale = float(splats.number("radius_scale"));
        if (!(s.radius_scale > 0.0f && s.radius_scale <= 10.0f)) splats.fail("must lie in (0, 10]", "radius_scale");
    }
    if (splats.has("context_color")) s.context_color = unitColor(splats, "context_color");
    if (splats.has("context_opacity")) s.context_opacity = unitNumber(splats, "context_opacity");
    splats.rejectUnknownKeys();
    return s;
}

RenderSettings readRender(ObjectReader render) {
    RenderSettings r;
    if (render.has("size")) {
        auto s = render.numbers<2>("size");
        if (s[0] < 1 || s[1] < 1 || s[0] > 16384 || s[1] > 16384 || s[0] != std::floor(s[0]) || s[1] != std::floor(s[1]))
            render.fail("must be two whole numbers between 1 and 16384", "size");
        r.width = uint32_t(s[0]);
        r.height = uint32_t(s[1]);
    }
    if (render.has("background")) r.background = render.vec3("background");
    if (render.has("sampling"))
        r.sampling = render.choice<Sampling>("sampling", {{"constant", Sampling::Constant},
                                                          {"linear", Sampling::Linear},
                                                          {"mean_value", Sampling::MeanValue},
                                                          {"adaptive", Sampling::Adaptive}});
    if (render.has("mode"))
        r.mode = render.choice<CompositeMode>("mode", {{"emission_absorption", CompositeMode::EmissionAbsorption},
                                                       {"iso_surface", CompositeMode::IsoSurface},
                                                       {"mip", CompositeMode::MaximumIntensity}});
    if (render.has("method"))
        r.method = render.choice<RenderMethod>("method", {{"ray_cast", RenderMethod::RayCast}, {"splats", RenderMethod::Splats}});
    if (render.has("splats")) r.splats = readSplats(render.child("splats"));
    if (render.has("focus_opacity")) r.focus_opacity = unitNumber(render, "focus_opacity");
    if (render.has("context_luminance")) r.context_luminance = unitNumber(render, "context_luminance");
    if (render.has("boundary")) {
        r.boundary = readBoundary(render.child("boundary"));
        if (r.boundary.style != BoundaryStyle::None && r.mode == CompositeMode::MaximumIntensity)
            render.fail("draws nothing under maximum intensity; use emission_absorption or iso_surface", "boundary");
    }
    if (render.has("step")) {
        r.step = float(render.number("step"));
        if (!(r.step > 0.0f)) render.fail("must be a positive world-space distance", "step");
    }
    if (render.has("termination_transparency")) {
        r.termination_transparency = float(render.number("termination_transparency"));
        if (r.termination_transparency < 0.0f || r.termination_transparency >= 1.0f)
            render.fail("must lie in [0, 1)", "termination_transparency");
    }
    if (render.has("depth_layers")) {
        const double layers = render.number("depth_layers");
        if (layers < 1 || layers > kMaxDepthLayers || layers != std::floor(layers))
            render.fail("must be a whole number from 1 to " + std::to_string(kMaxDepthLayers), "depth_layers");
        r.depth_layers = uint32_t(layers);
    }
    if (render.has("max_cells_per_brick")) {
        const double cells = render.number("max_cells_per_brick");
        if (cells < kMinCellsPerBrick || cells > kMaxCellsPerBrick || cells != std::floor(cells))
            render.fail("must be a whole number from " + std::to_string(kMinCellsPerBrick) + " to " +
                            std::to_string(kMaxCellsPerBrick),
                        "max_cells_per_brick");
        r.max_cells_per_brick = uint32_t(cells);
    }
    if (render.has("surface_layers")) {
        const double layers = render.number("surface_layers");
        if (layers < 1 || layers > 16 || layers != std::floor(layers))
            render.fail("must be a whole number from 1 to 16", "surface_layers");
        r.surface_layers = uint32_t(layers);
    }
    if (render.has("gpu_budget_mib")) {
        r.gpu_budget_mib = render.number("gpu_budget_mib");
        if (!(r.gpu_budget_mib >= 0.0 && r.gpu_budget_mib <= 1048576.0))
            render.fail("must be a number of MiB from 0 (no budget) to 1048576", "gpu_budget_mib");
    }
    if (render.has("quality"))
        r.quality = render.choice<Quality>("quality", {{"high", Quality::High}, {"low", Quality::Low}});
    if (render.has("resample_scale")) {
        const double scale = render.number("resample_scale");
        if (scale != 1 && scale != 2 && scale != 4 && scale != 8) render.fail("must be 1, 2, 4 or 8", "resample_scale");
        r.resample_scale = uint32_t(scale);
    }
    if (render.has("all_resampled")) r.all_resampled = render.boolean("all_resampled");
    if (render.has("tint_resampled")) r.tint_resampled = render.boolean("tint_resampled");
    render.rejectUnknownKeys();
    return r;
}

std::vector<SliceSpec> readSlices(ObjectReader& root) {
    std::vector<SliceSpec> slices;
    for (ObjectReader slice : root.objects("slices")) {
        SliceSpec spec;
        const auto origin = slice.numbers<3>("origin");
        const auto normal = slice.numbers<3>("normal");
        spec.origin = {origin[0], origin[1], origin[2]};
        spec.normal = {normal[0], normal[1], normal[2]};
        if (glm::dot(spec.normal, spec.normal) == 0.0) slice.fail("must not be zero", "normal");
        if (slice.has("opacity")) {
            spec.opacity = float(slice.number("opacity"));
            if (!(spec.opacity > 0.0f && spec.opacity <= 1.0f)) slice.fail("must lie in (0, 1]", "opacity");
        }
        slice.rejectUnknownKeys();
        slices.push_back(spec);
    }
    return slices;
}

std::vector<ContextGeometry> readContext(ObjectReader& root, const std::filesystem::path& origin) {
    std::vector<ContextGeometry> context;
    for (ObjectReader entry : root.objects("context")) {
        ContextGeometry geometry;
        if (!entry.has("path")) entry.fail("must name a glTF file in 'path'");
        geometry.path = entry.string("path");
        if (geometry.path.is_relative() && origin.has_parent_path()) geometry.path = origin.parent_path() / geometry.path;
        const std::string extension = geometry.path.extension().string();
        if (extension != ".gltf" && extension != ".glb") entry.fail("must name a .gltf or .glb file", "path");
        if (entry.has("color")) geometry.color = unitColor(entry, "color");
        if (entry.has("opacity")) {
            geometry.opacity = float(entry.number("opacity"));
            if (!(*geometry.opacity > 0.0f && *geometry.opacity <= 1.0f)) entry.fail("must lie in (0, 1]", "opacity");
        }
        if (entry.has("shaded")) geometry.shaded = entry.boolean("shaded");
        entry.rejectUnknownKeys();
        context.push_back(std::move(geometry));
    }
    return context;
}

}  // namespace

const char* samplingName(Sampling sampling) {
    switch (sampling) {
        case Sampling::Constant: return "constant";
        case Sampling::Linear: return "linear";
        case Sampling::MeanValue: return "mean_value";
        case Sampling::Adaptive: return "adaptive";
    }
    return "linear";
}

Scene parseScene(const std::string& text, const std::filesystem::path& origin) {
    const std::string name = origin.string();
    json document;
    try {
        document = json::parse(text);
    } catch (const json::exception& e) {  // parse errors, and numbers beyond a double (out_of_range)
        throw SceneError(name + ": not valid JSON (" + e.what() + ")");
    }
    ObjectReader root(document, "", name);
    Scene scene;
    scene.file = origin;
    if (!root.has("data")) root.fail("has no 'data' section naming what to render");
    scene.data = readData(root.child("data"), origin);
    if (root.has("camera")) {
        scene.camera = readCamera(root.child("camera"));
        scene.cameraGiven = true;
    }
    if (root.has("transfer_function"))
        scene.transfer = readTransfer(root.child("transfer_function"), scene.transferRangeGiven);
    else
        scene.transfer = defaultTransfer();
    if (root.has("render")) scene.render = readRender(root.child("render"));
    if (root.has("doi")) scene.doi = readDoi(root.child("doi"));
    if (root.has("lines")) scene.lines = readLinePlot(root.child("lines"));
    if (root.has("slices")) scene.slices = readSlices(root);
    if (root.has("context")) scene.context = readContext(root, origin);
    if (root.has("views")) {
        if (scene.lines) root.fail("and 'lines' both say what to draw; put the line plot into 'views'", "views");
        const json& views = root.get("views");
        if (!views.is_array() || views.empty()) root.fail("must be a non-empty array of \"volume\" or {\"lines\": {...}}", "views");
        for (size_t i = 0; i < views.size(); ++i) {
            if (views[i].is_string() && views[i].get<std::string>() == "volume") {
                scene.views.emplace_back();
                continue;
            }
            const std::string where = root.keyPath("views") + "[" + std::to_string(i) + "]";
            if (!views[i].is_object() || !views[i].contains("lines"))
                throw SceneError(name + ": key '" + where + "' must be \"volume\" or {\"lines\": {...}}");
            ObjectReader entry(views[i], where, name);
            scene.views.push_back(readLinePlot(entry.child("lines")));
            entry.rejectUnknownKeys();
        }
    }
    if (scene.lines) addViewBrushes(*scene.lines, scene.doi, name, "lines");
    for (size_t i = 0; i < scene.views.size(); ++i)
        if (scene.views[i]) addViewBrushes(*scene.views[i], scene.doi, name, "views[" + std::to_string(i) + "].lines");
    root.rejectUnknownKeys();
    return scene;
}

Scene loadScene(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SceneError(file.string() + ": cannot open the scene file");
    std::stringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), file);
}

}  // namespace facetray::scene
