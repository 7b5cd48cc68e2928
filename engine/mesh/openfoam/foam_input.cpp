#include "mesh/openfoam/foam_input.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <utility>

#include <zlib.h>

#include "mesh/memory_limit.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh::openfoam {

// Fills a window from the file: read() gives up to `max` bytes, 0 at the end.
class ByteSource {
public:
    virtual ~ByteSource() = default;
    virtual size_t read(char* out, size_t max) = 0;
};

namespace {

constexpr size_t kHeaderPeekBytes = 16 * 1024;  // banners and headers take about 1 KB
constexpr size_t kWindowBytes = 1 << 20;         // what one refill reads
constexpr uint64_t kDeflateMaxRatio = 1032;      // deflate expands no byte further

bool isGzipName(const std::filesystem::path& path) { return path.extension() == ".gz"; }

class PlainFile : public ByteSource {
public:
    explicit PlainFile(const std::filesystem::path& path) : name_(path.string()), in_(path, std::ios::binary) {
        if (!in_) throw MeshError(name_ + ": cannot be opened for reading.");
    }
    size_t read(char* out, size_t max) override {
        in_.read(out, std::streamsize(max));
        if (in_.bad()) throw MeshError(name_ + ": could not be read to its end.");
        return size_t(in_.gcount());
    }

private:
    std::string name_;
    std::ifstream in_;
};

class GzipFile : public ByteSource {
public:
    explicit GzipFile(const std::filesystem::path& path) : name_(path.string()) {
        {
            std::ifstream in(path, std::ios::binary);
            unsigned char magic[2] = {0, 0};
            in.read(reinterpret_cast<char*>(magic), 2);
            if (!in || magic[0] != 0x1f || magic[1] != 0x8b)
                throw MeshError(name_ + ": is named .gz but does not hold gzip data.");
        }
        file_ = gzopen(name_.c_str(), "rb");
        if (!file_) throw MeshError(name_ + ": cannot be opened for reading.");
        gzbuffer(file_, 256 * 1024);
    }
    ~GzipFile() override {
        if (file_) gzclose(file_);
    }
    size_t read(char* out, size_t max) override {
        if (!file_) return 0;
        const int got = gzread(file_, out, unsigned(std::min<size_t>(max, INT32_MAX)));
        if (got < 0) {
            int code = 0;
            const std::string why = gzerror(file_, &code);
            throw MeshError(name_ + ": is corrupt gzip data (" + why + ").");
        }
        if (got > 0) return size_t(got);
        const int closed = gzclose(std::exchange(file_, nullptr));
        if (closed != Z_OK) throw MeshError(name_ + ": is truncated gzip data (it ends inside the compressed stream).");
        return 0;
    }

private:
    std::string name_;
    gzFile file_ = nullptr;
};

constexpr std::array<bool, 256> kDelimiters = [] {
    std::array<bool, 256> table{};
    for (const char c : std::string_view(" \t\r\n\f\v;{}()[]\"")) table[static_cast<unsigned char>(c)] = true;
    return table;
}();

bool isDelimiter(char c) { return kDelimiters[static_cast<unsigned char>(c)]; }
bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

std::optional<std::filesystem::path> findFoamFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return path;
    std::filesystem::path gz = path;
    gz += ".gz";
    if (std::filesystem::is_regular_file(gz, ec)) return gz;
    return std::nullopt;
}

FoamInput::FoamInput() = default;
FoamInput::FoamInput(FoamInput&&) noexcept = default;
FoamInput& FoamInput::operator=(FoamInput&&) noexcept = default;
FoamInput::~FoamInput() = default;

FoamInput FoamInput::open(const std::filesystem::path& path) {
    const std::optional<std::filesystem::path> found = findFoamFile(path);
    if (!found) throw MeshError(path.string() + ": does not exist (nor does " + path.string() + ".gz).");
    FoamInput input;
    input.fileName_ = found->string();
    const uint64_t fileBytes = std::filesystem::file_size(*found);
    if (isGzipName(*found)) {
        input.source_ = std::make_unique<GzipFile>(*found);
        input.sizeBound_ = saturatingProduct(fileBytes, kDeflateMaxRatio);
    } else {
        input.source_ = std::make_unique<PlainFile>(*found);
        input.sizeBound_ = fileBytes;
    }
    input.parseHeader();
    return input;
}

std::optional<FoamHeader> FoamInput::peekHeader(const std::filesystem::path& path) {
    const std::optional<std::filesystem::path> found = findFoamFile(path);
    if (!found) return std::nullopt;
    try {
        FoamInput input;
        input.fileName_ = found->string();
        if (isGzipName(*found))
            input.source_ = std::make_unique<GzipFile>(*found);
        else
            input.source_ = std::make_unique<PlainFile>(*found);
        input.readLimit_ = kHeaderPeekBytes;
        input.parseHeader();
        return input.header_;
    } catch (const MeshError&) {
        return std::nullopt;
    }
}

bool FoamInput::ensure(size_t bytes) {
    if (text_.size() - pos_ >= bytes) return true;
    if (exhausted_) return false;
    if (pos_ > 0) {
        if (!header_.binary) linesConsumed_ += uint64_t(std::count(text_.begin(), text_.begin() + ptrdiff_t(pos_), '\n'));
        consumed_ += pos_;
        text_.erase(0, pos_);
        pos_ = 0;
    }
    while (text_.size() < bytes && !exhausted_) {
        const uint64_t allowed = readLimit_ - std::min(readLimit_, consumed_ + text_.size());
        const size_t want = size_t(std::min<uint64_t>(std::max(kWindowBytes, bytes - text_.size()), allowed));
        const size_t held = text_.size();
        text_.resize(held + want);
        const size_t got = want ? source_->read(text_.data() + held, want) : 0;
        text_.resize(held + got);
        if (got == 0) exhausted_ = true;
    }
    return text_.size() >= bytes;
}

void FoamInput::fail(const std::string& what) const {
    const size_t at = std::min(pos_, text_.size());
    if (header_.binary) throw MeshError(fileName_ + ": at byte " + std::to_string(consumed_ + at) + ": " + what);
    const uint64_t line = 1 + linesConsumed_ + uint64_t(std::count(text_.begin(), text_.begin() + ptrdiff_t(at), '\n'));
    throw MeshError(fileName_ + ":" + std::to_string(line) + ": " + what);
}

void FoamInput::skipLine() {
    while (true) {
        const size_t end = text_.find('\n', pos_);
        if (end != std::string::npos) {
            pos_ = end;
            return;
        }
        pos_ = text_.size();
        if (!ensure(1)) return;
    }
}

void FoamInput::skipSpace() {
    while (ensure(1)) {
        while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
        if (pos_ < text_.size() && text_[pos_] != '/') return;
        if (pos_ == text_.size()) continue;
        if (!ensure(2)) return;
        const char next = text_[pos_ + 1];
        if (next == '/') {
            skipLine();
        } else if (next == '*') {
            pos_ += 2;
            while (true) {
                const size_t end = text_.find("*/", pos_);
                if (end != std::string::npos) {
                    pos_ = end + 2;
                    break;
                }
                pos_ = std::max(pos_, text_.size() - 1);  // a '*' at the end may start the "*/"
                if (!ensure(2)) fail("a /* comment is never closed.");
            }
        } else {
            return;
        }
    }
}

bool FoamInput::atEnd() {
    skipSpace();
    return !ensure(1);
}

char FoamInput::peek() {
    skipSpace();
    if (!ensure(1)) fail("the file ends unexpectedly (is it truncated?).");
    return text_[pos_];
}

void FoamInput::expect(char c, std::string_view context) {
    const char got = peek();
    if (got != c)
        fail("expected '" + std::string(1, c) + "' " + std::string(context) + " but found '" + std::string(1, got) + "'.");
    ++pos_;
}

size_t FoamInput::tokenLength() {
    size_t length = 0;
    while (true) {
        while (pos_ + length < text_.size() && !isDelimiter(text_[pos_ + length])) ++length;
        if (pos_ + length < text_.size() || !ensure(length + 1)) return length;
    }
}

std::string FoamInput::readWord() {
    const char first = peek();
    if (first == '"') {
        size_t end;
        while ((end = text_.find('"', pos_ + 1)) == std::string::npos)
            if (!ensure(text_.size() - pos_ + 1)) fail("a quoted string is never closed.");
        std::string word = text_.substr(pos_ + 1, end - pos_ - 1);
        pos_ = end + 1;
        return word;
    }
    const size_t length = tokenLength();
    if (length == 0) fail("expected a word but found '" + std::string(1, first) + "'.");
    std::string word = text_.substr(pos_, length);
    pos_ += length;
    return word;
}

int64_t FoamInput::readLabel() {
    skipSpace();
    if (!ensure(1)) fail("the file ends where an integer was expected (is it truncated?).");
    const size_t length = tokenLength();
    int64_t value = 0;
    const char* begin = text_.data() + pos_;
    auto [next, ec] = std::from_chars(begin, begin + length, value);
    if (ec != std::errc() || next != begin + length) {
        ensure(20);
        fail("expected an integer but found '" + text_.substr(pos_, 20) + "'.");
    }
    pos_ += length;
    return value;
}

double FoamInput::readScalar() {
    skipSpace();
    if (!ensure(1)) fail("the file ends where a number was expected (is it truncated?).");
    const size_t length = tokenLength();
    double value = 0;
    const char* begin = text_.data() + pos_;
    auto [next, ec] = std::from_chars(begin, begin + length, value);
    if (ec == std::errc::result_out_of_range) fail("a number is out of the range of a double.");
    if (ec != std::errc() || next != begin + length) {
        ensure(20);
        fail("expected a number but found '" + text_.substr(pos_, 20) + "'.");
    }
    pos_ += length;
    return value;
}
void FoamInput::parseHeader() {
    skipSpace();
    if (atEnd() || readWord() != "FoamFile") {
        pos_ = 0;
        fail("is not an OpenFOAM file (it does not start with a FoamFile header).");
    }
    expect('{', "after FoamFile");
    while (peek() != '}') {
        const std::string key = readWord();
        std::string value;
        while (peek() != ';') {
            if (!value.empty()) value += ' ';
            value += readWord();
        }
        ++pos_;
        if (key == "format") header_.format = value;
        if (key == "class") header_.className = value;
        if (key == "object") header_.object = value;
        if (key == "note") header_.note = value;
        if (key == "arch") {
            if (value.find("MSB") != std::string::npos) fail("is big-endian (arch \"" + value + "\"), which is not supported.");
            auto bits = [&](std::string_view name) -> int {
                const size_t at = value.find(name);
                if (at == std::string::npos) return 0;
                return std::atoi(value.c_str() + at + name.size());
            };
            if (const int label = bits("label=")) header_.labelBytes = label / 8;
            if (const int scalar = bits("scalar=")) header_.scalarBytes = scalar / 8;
            if (header_.labelBytes != 4 && header_.labelBytes != 8) fail("has an unsupported label size in arch \"" + value + "\".");
            if (header_.scalarBytes != 4 && header_.scalarBytes != 8) fail("has an unsupported scalar size in arch \"" + value + "\".");
        }
    }
    ++pos_;
    if (header_.format != "ascii" && header_.format != "binary") fail("has an unknown format '" + header_.format + "'.");
    header_.binary = header_.format == "binary";
}

void FoamInput::skipValue() {
    int depth = 0;
    while (true) {
        const char c = peek();
        if (c == '"') {
            readWord();
            continue;
        }
        if (c == '#') {  // directives such as #include run to the end of their line
            skipLine();
            if (depth == 0) return;
            continue;
        }
        ++pos_;
        if (c == '{' || c == '(' || c == '[') ++depth;
        if (c == '}' || c == ')' || c == ']') {
            if (--depth < 0) fail("has an unbalanced '" + std::string(1, c) + "'.");
            if (depth == 0 && c == '}') {
                if (peek() == ';') ++pos_;
                return;
            }
        }
        if (c == ';' && depth == 0) return;
    }
}

bool FoamInput::seekEntry(std::string_view keyword) {
    while (!atEnd()) {
        if (text_[pos_] == '#') {
            skipValue();
            continue;
        }
        if (readWord() == keyword) return true;
        skipValue();
    }
    return false;
}

size_t FoamInput::readCount(std::string_view what) {
    const int64_t count = readLabel();
    if (count < 0) fail("the " + std::string(what) + " list has a negative size " + std::to_string(count) + ".");
    return size_t(count);
}

void FoamInput::checkCountFits(size_t count, std::string_view what) const {
    // Every listed entry takes at least one byte, so a count beyond the file is corrupt (and
    // must not be allocated).
    if (count > sizeBound_ - std::min(sizeBound_, offset()))
        fail("the " + std::string(what) + " list claims " + std::to_string(count) +
             " entries, more than the rest of the file can hold (is it truncated?).");
}

void FoamInput::requireListMemory(size_t count, size_t bytesEach, std::string_view what) const {
    const std::string excess = memoryLimitExcess(saturatingProduct(count, bytesEach), "the " + std::string(what) + " list of " + std::to_string(count) + " entries");
    if (!excess.empty()) fail(excess + ".");
}

const char* FoamInput::readRaw(size_t bytes, std::string_view what) {
    if (!ensure(bytes))
        fail("the binary " + std::string(what) + " list needs " + std::to_string(bytes) + " bytes but the file ends after " +
             std::to_string(text_.size() - pos_) + " (is it truncated?).");
    const char* p = text_.data() + pos_;
    pos_ += bytes;
    return p;
}

double FoamInput::readScalarBinary(const char* p) const {
    if (header_.scalarBytes == 8) {
        double d;
        std::memcpy(&d, p, 8);
        return d;
    }
    float f;
    std::memcpy(&f, p, 4);
    return f;
}

int64_t FoamInput::readLabelBinary(const char* p) const {
    if (header_.labelBytes == 8) {
        int64_t v;
        std::memcpy(&v, p, 8);
        return v;
    }
    int32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

uint32_t FoamInput::checkedLabel(int64_t value, std::string_view what) const {
    if (value < 0 || value > INT32_MAX)
        fail("the " + std::string(what) + " list holds the label " + std::to_string(value) +
             ", which is negative or does not fit 32 bits.");
    return uint32_t(value);
}

FoamInput::ListStart FoamInput::beginList(std::string_view what) {
    ListStart list{readCount(what), false};
    if (peek() == '{') {
        ++pos_;
        list.uniform = true;
        return list;
    }
    expect('(', "to open the " + std::string(what) + " list");
    checkCountFits(list.count, what);
    return list;
}

uint32_t FoamInput::nextLabel(std::string_view what) {
    const int64_t value = header_.binary ? readLabelBinary(readRaw(size_t(header_.labelBytes), what)) : readLabel();
    return checkedLabel(value, what);
}

void FoamInput::nextTuple(double* out, int components, std::string_view what) {
    if (header_.binary) {
        const char* raw = readRaw(size_t(components * header_.scalarBytes), what);
        for (int c = 0; c < components; ++c) out[c] = readScalarBinary(raw + c * header_.scalarBytes);
        return;
    }
    if (components == 1) {
        out[0] = readScalar();
        return;
    }
    if (peek() != '(') fail("expected '(' to open a vector in the " + std::string(what) + " list.");
    ++pos_;
    for (int c = 0; c < components; ++c) out[c] = readScalar();
    if (peek() != ')') fail("expected ')' to close a vector in the " + std::string(what) + " list.");
    ++pos_;
}

void FoamInput::endList(const ListStart& list, std::string_view what) {
    if (list.uniform) {
        expect('}', "after a uniform list value");
        return;
    }
    if (peek() != ')')
        fail("the " + std::string(what) + " list has more than the " + std::to_string(list.count) +
             " entries its size says, or a bad entry.");
    ++pos_;
}

std::vector<uint32_t> FoamInput::readLabelList(std::string_view what) {
    LabelStream stream(*this, std::string(what));
    requireListMemory(stream.size(), sizeof(uint32_t), what);
    std::vector<uint32_t> labels(stream.size());
    for (uint32_t& label : labels) label = stream.next();
    stream.finish();
    return labels;
}

std::vector<double> FoamInput::readScalarList(int components, std::string_view what) {
    TupleStream stream(*this, components, std::string(what));
    requireListMemory(stream.size(), size_t(components) * sizeof(double), what);
    std::vector<double> values(stream.size() * size_t(components));
    for (size_t i = 0; i < stream.size(); ++i) stream.next(values.data() + i * size_t(components));
    stream.finish();
    return values;
}

LabelStream::LabelStream(FoamInput& in, std::string what) : in_(in), what_(std::move(what)), list_(in.beginList(what_)) {
    if (list_.uniform) {
        value_ = in_.nextLabel(what_);
        in_.endList(list_, what_);
    }
}

void LabelStream::finish() {
    if (!list_.uniform) in_.endList(list_, what_);
}

TupleStream::TupleStream(FoamInput& in, int components, std::string what)
    : in_(in), components_(components), what_(std::move(what)), list_(in.beginList(what_)) {
    if (list_.uniform) {
        uniform_.resize(size_t(components));
        in_.nextTuple(uniform_.data(), components_, what_);
        in_.endList(list_, what_);
    }
}

void TupleStream::next(double* out) {
    if (list_.uniform)
        std::copy(uniform_.begin(), uniform_.end(), out);
    else
        in_.nextTuple(out, components_, what_);
}

void TupleStream::finish() {
    if (!list_.uniform) in_.endList(list_, what_);
}

}  // namespace facetray::mesh::openfoam
