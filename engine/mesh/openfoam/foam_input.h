// One OpenFOAM file read as a stream (gunzipped if it is a .gz), its FoamFile header, and a
// cursor that reads its body: words, numbers and lists in ASCII or binary as the header says.
// Only a window of the file is held (about a megabyte), so a list can be read an entry at a
// time (LabelStream, TupleStream) without the file or the list in memory: the whole-case
// reader and the part reader (openfoam_part_reader.h) parse through the same cursor.
// Every error names the file and the line (ASCII) or byte offset (binary) where it stopped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facetray::mesh::openfoam {

struct FoamHeader {
    std::string format = "ascii";
    std::string className;  // "faceList", "faceCompactList", "labelList", "vectorField", "volScalarField", ...
    std::string object;
    std::string note;       // owner and neighbour carry "nPoints:.. nCells:.. nFaces:.. nInternalFaces:.."
    bool binary = false;
    int labelBytes = 4;     // from arch "LSB;label=32;scalar=64"
    int scalarBytes = 8;
};

// `path` if it exists, else `path`.gz if that exists, else nothing.
std::optional<std::filesystem::path> findFoamFile(const std::filesystem::path& path);

// Where the bytes come from: a plain file or a gzip stream (foam_input.cpp).
class ByteSource;

class FoamInput {
public:
    // Opens the file (see findFoamFile) and reads its header; throws MeshError if it is
    // missing, unreadable, not gzip when named .gz, or has no valid FoamFile header.
    static FoamInput open(const std::filesystem::path& path);
    // The header only, reading no more of the file than it needs; nothing if the file has no
    // FoamFile header (it is then not an OpenFOAM object).
    static std::optional<FoamHeader> peekHeader(const std::filesystem::path& path);

    FoamInput(FoamInput&&) noexcept;
    FoamInput& operator=(FoamInput&&) noexcept;
    ~FoamInput();

    const FoamHeader& header() const { return header_; }
    const std::string& fileName() const { return fileName_; }
    // The bytes of the file held at the moment (the read window).
    size_t bufferedBytes() const { return text_.capacity(); }

    [[noreturn]] void fail(const std::string& what) const;

    void skipSpace();
    bool atEnd();
    char peek();
    void expect(char c, std::string_view context);
    // An identifier, keyword or (unquoted) quoted string.
    std::string readWord();
    int64_t readLabel();
    double readScalar();

    // Skips top-level entries ("key value;" or "key { ... }") until `keyword`; false at the end.
    bool seekEntry(std::string_view keyword);
    // Skips one entry's value up to and including its ';' (or its closing '}').
    void skipValue();

    // A list of labels "N ( ... )", "N{v}" in ASCII or binary. Throws if a label is negative
    // or does not fit 32 bits.
    std::vector<uint32_t> readLabelList(std::string_view what);
    // A list of N tuples of `components` scalars: "N ( s ... )" or "N ( (x y z) ... )",
    // "N{...}", ASCII or binary.
    std::vector<double> readScalarList(int components, std::string_view what);

    // The list grammar, shared by the whole lists above and the streams below.
    struct ListStart {
        size_t count = 0;
        bool uniform = false;  // "N{v}": one value stands for every entry
    };
    // "N (" or "N {": the count, checked against the rest of the file unless uniform.
    ListStart beginList(std::string_view what);
    // The next entry of an open list.
    uint32_t nextLabel(std::string_view what);
    void nextTuple(double* out, int components, std::string_view what);
    // The ')' (or, uniform, the '}') after the entries.
    void endList(const ListStart& list, std::string_view what);
    // A negative or over-32-bit label is an error naming the list.
    uint32_t checkedLabel(int64_t value, std::string_view what) const;
    // Fails where `count` entries of `bytesEach` bytes exceed the memory limit.
    void requireListMemory(size_t count, size_t bytesEach, std::string_view what) const;

private:
    FoamInput();
    void parseHeader();
    size_t readCount(std::string_view what);
    void checkCountFits(size_t count, std::string_view what) const;
    const char* readRaw(size_t bytes, std::string_view what);
    double readScalarBinary(const char* p) const;
    int64_t readLabelBinary(const char* p) const;

    // At least `bytes` unread bytes in the window (false where the file ends first); what was
    // read before the cursor is dropped.
    bool ensure(size_t bytes);
    // Skips to the next newline (or the end of the file).
    void skipLine();
    // The length of the token at the cursor (up to the next delimiter or the end of the file).
    size_t tokenLength();
    uint64_t offset() const { return consumed_ + pos_; }

    std::string fileName_;
    std::unique_ptr<ByteSource> source_;
    std::string text_;              // the window: file bytes consumed_ .. consumed_ + size
    size_t pos_ = 0;                // the cursor in the window
    uint64_t consumed_ = 0;         // bytes dropped before the window
    uint64_t linesConsumed_ = 0;    // newlines in them (ASCII line numbers)
    uint64_t readLimit_ = UINT64_MAX;
    uint64_t sizeBound_ = UINT64_MAX;  // the most bytes the file can hold (unpacked)
    bool exhausted_ = false;
    FoamHeader header_;
};

// A label list read an entry at a time: the count and '(' on construction, next() for each
// of size() entries, then finish() for the ')'. A uniform list repeats its one value.
class LabelStream {
public:
    LabelStream(FoamInput& in, std::string what);
    size_t size() const { return list_.count; }
    uint32_t next() { return list_.uniform ? value_ : in_.nextLabel(what_); }
    void finish();
    FoamInput& input() { return in_; }

private:
    FoamInput& in_;
    std::string what_;
    FoamInput::ListStart list_;
    uint32_t value_ = 0;
};

// A list of scalar tuples (scalars or vectors) read a tuple at a time, as LabelStream.
class TupleStream {
public:
    TupleStream(FoamInput& in, int components, std::string what);
    size_t size() const { return list_.count; }
    void next(double* out);
    void finish();

private:
    FoamInput& in_;
    int components_;
    std::string what_;
    FoamInput::ListStart list_;
    std::vector<double> uniform_;
};

}  // namespace facetray::mesh::openfoam
