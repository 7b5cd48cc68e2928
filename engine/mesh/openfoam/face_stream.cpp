#include "mesh/openfoam/face_stream.h"

#include <string>

namespace facetray::mesh::openfoam {

FaceStream::FaceStream(const std::filesystem::path& facesFile) : in_(FoamInput::open(facesFile)) {
    const std::string& className = in_.header().className;
    if (className == "faceCompactList") {
        offsets_.emplace(in_, "face offsets");
        if (offsets_->size() == 0) in_.fail("the face offsets do not run from 0 to the face vertices.");
        count_ = offsets_->size() - 1;
        if (offsets_->next() != 0) in_.fail("the face offsets do not start at 0.");
        vertexInput_.emplace(FoamInput::open(facesFile));
        LabelStream skipped(*vertexInput_, "face offsets");
        for (size_t i = 0; i < skipped.size(); ++i) skipped.next();
        skipped.finish();
        vertexList_.emplace(*vertexInput_, "face vertices");
        return;
    }
    if (className != "faceList") in_.fail("has class '" + className + "' where faceList or faceCompactList was expected.");
    list_ = in_.beginList("face");
    if (list_->uniform) in_.fail("the face list is uniform, which a list of faces cannot be.");
    count_ = list_->count;
}

const std::vector<uint32_t>& FaceStream::next() {
    vertices_.clear();
    if (offsets_) {
        const uint32_t end = offsets_->next();
        if (end < offset_) in_.fail("face " + std::to_string(face_) + " has a decreasing offset.");
        if (end > vertexList_->size())
            in_.fail("the face offsets do not run from 0 to the " + std::to_string(vertexList_->size()) + " face vertices.");
        for (uint32_t v = offset_; v < end; ++v) vertices_.push_back(vertexList_->next());
        offset_ = end;
    } else if (in_.header().binary) {
        LabelStream face(in_, "face");
        for (size_t i = 0; i < face.size(); ++i) vertices_.push_back(face.next());
        face.finish();
    } else {
        const int64_t n = in_.readLabel();
        if (n < 0) in_.fail("face " + std::to_string(face_) + " has a negative vertex count.");
        if (in_.peek() != '(') in_.fail("expected '(' to open face " + std::to_string(face_) + ".");
        in_.expect('(', "to open a face");
        for (int64_t i = 0; i < n; ++i) vertices_.push_back(in_.checkedLabel(in_.readLabel(), "face"));
        if (in_.peek() != ')')
            in_.fail("face " + std::to_string(face_) + " has more vertices than its count " + std::to_string(n) + ", or a bad entry.");
        in_.expect(')', "to close a face");
    }
    ++face_;
    return vertices_;
}

void FaceStream::finish() {
    if (offsets_) {
        offsets_->finish();
        if (offset_ != vertexList_->size())
            in_.fail("the face offsets do not run from 0 to the " + std::to_string(vertexList_->size()) + " face vertices.");
        vertexList_->finish();
        return;
    }
    in_.endList(*list_, "face");
}

size_t FaceStream::bufferedBytes() const {
    return in_.bufferedBytes() + (vertexInput_ ? vertexInput_->bufferedBytes() : 0) + vertices_.capacity() * sizeof(uint32_t);
}

void readFaces(const std::filesystem::path& facesFile, std::vector<uint32_t>& offsets, std::vector<uint32_t>& vertices) {
    FaceStream faces(facesFile);
    offsets.assign(1, 0);
    offsets.reserve(faces.size() + 1);
    vertices.clear();
    vertices.reserve(faces.size() * 4);
    for (size_t f = 0; f < faces.size(); ++f) {
        const std::vector<uint32_t>& face = faces.next();
        vertices.insert(vertices.end(), face.begin(), face.end());
        offsets.push_back(uint32_t(vertices.size()));
    }
    faces.finish();
}

}  // namespace facetray::mesh::openfoam
