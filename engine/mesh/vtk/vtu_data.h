// Decoding one XML DataArray's bytes as VTK writes them: base64 text or raw bytes, a
// UInt32 or UInt64 size header, optionally zlib blocks with vtkZLibDataCompressor's header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facetray::mesh::vtk {

// A forward-only source of bytes: raw bytes or base64 text decoded as it is read.
// Base64 is decoded one 4-character group at a time, so several separately padded
// encodings in a row (VTK encodes header and data apart) read as one byte sequence.
class ByteSource {
public:
    static ByteSource raw(std::string_view bytes);
    static ByteSource base64(std::string_view text);

    // Appends the next n bytes to out; throws std::runtime_error when the data ends first
    // or the base64 text holds a character outside its alphabet.
    void read(size_t n, std::vector<uint8_t>& out);
    // An upper bound on the bytes still available, to reject absurd sizes before allocating.
    size_t remainingBound() const;

private:
    ByteSource(std::string_view data, bool isBase64) : data_(data), base64_(isBase64) {}
    std::string_view data_;
    bool base64_;
    size_t position_ = 0;
    std::vector<uint8_t> pending_;  // decoded bytes of a group not yet handed out
};

struct BinaryLayout {
    int headerBytes = 4;      // 4 (UInt32) or 8 (UInt64)
    bool bigEndian = false;   // byte order of the header and the data
    bool compressed = false;  // vtkZLibDataCompressor blocks
};

// The array's data bytes (still in the file's byte order); throws std::runtime_error
// saying what is wrong with the header, the blocks or the length.
std::vector<uint8_t> readBinaryBlock(ByteSource& source, const BinaryLayout& layout);

}  // namespace facetray::mesh::vtk
