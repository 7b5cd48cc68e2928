#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "volume/nrrd_reader.h"

using namespace facetray::volume;
namespace fs = std::filesystem;

namespace {

fs::path outputDir() {
    const fs::path dir = fs::path(FACETRAY_TEST_OUTPUT_DIR) / "nrrd";
    fs::create_directories(dir);
    return dir;
}

std::string bytesOf(const void* data, size_t size) { return std::string(static_cast<const char*>(data), size); }

// Samples as the file stores them, in the requested byte order.
template <typename T>
std::string encode(const std::vector<T>& values, bool big_endian) {
    std::string out;
    for (T v : values) {
        std::string b = bytesOf(&v, sizeof(T));
        if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b.begin(), b.end());
        out += b;
    }
    return out;
}

std::string gzip(const std::string& raw) {
    z_stream stream{};
    deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&stream, uLong(raw.size())) + 32, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
    stream.avail_in = uInt(raw.size());
    stream.next_out = reinterpret_cast<Bytef*>(out.data());
    stream.avail_out = uInt(out.size());
    deflate(&stream, Z_FINISH);
    out.resize(stream.total_out);
    deflateEnd(&stream);
    return out;
}

fs::path writeFile(const std::string& name, const std::string& contents) {
    const fs::path path = outputDir() / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
}

// A 2x3x2 grid with values 0..11 scaled by `scale`.
template <typename T>
std::vector<T> ramp(T scale) {
    std::vector<T> values(12);
    for (size_t i = 0; i < values.size(); ++i) values[i] = T(T(i) * scale);
    return values;
}

const std::string kSizes = "dimension: 3\nsizes: 2 3 2\n";

void expectError(const fs::path& path, const std::string& fragment) {
    try {
        readNrrd(path);
        FAIL() << path << ": expected an error containing '" << fragment << "'";
    } catch (const VolumeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
    }
}

template <typename T>
void expectRampRoundTrip(const std::string& type, T scale) {
    for (bool big : {false, true}) {
        const std::string name = "ramp_" + type + (big ? "_big" : "_little") + ".nrrd";
        const fs::path path = writeFile(name, "NRRD0004\ntype: " + type + "\n" + kSizes + "encoding: raw\nendian: " +
                                                  (big ? "big" : "little") + "\n\n" + encode(ramp(scale), big));
        const ScalarGrid grid = readNrrd(path);
        ASSERT_EQ(grid.dims, glm::uvec3(2, 3, 2)) << name;
        const auto expected = ramp(scale);
        for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(grid.values[i], float(expected[i])) << name;
    }
}

}  // namespace

TEST(NrrdReader, ReadsEverySampleTypeInBothByteOrders) {
    expectRampRoundTrip<uint8_t>("uchar", 20);
    expectRampRoundTrip<int8_t>("int8", -10);
    expectRampRoundTrip<uint16_t>("unsigned short", 5000);
    expectRampRoundTrip<int16_t>("short", -2000);
    expectRampRoundTrip<uint32_t>("uint32", 300000000u);
    expectRampRoundTrip<int32_t>("int", -100000);
    expectRampRoundTrip<float>("float", 0.25f);
    expectRampRoundTrip<double>("double", -1.5);
}

TEST(NrrdReader, ReadsSpacingsDirectionsAndOrigin) {
    const std::string payload = encode(ramp<float>(1.0f), false);
    const ScalarGrid spaced = readNrrd(writeFile(
        "spacings.nrrd", "NRRD0004\n# a comment\ntype: float\n" + kSizes +
                             "spacings: 0.5 2 4\nspace origin: (1,2,3)\nkinds: domain domain domain\n"
                             "encoding: raw\nendian: little\nmy key:=my value\n\n" + payload));
    EXPECT_EQ(spaced.spacing, glm::vec3(0.5f, 2.0f, 4.0f));
    EXPECT_EQ(spaced.origin, glm::vec3(1.0f, 2.0f, 3.0f));

    // A negative direction mirrors that axis: x decreases with i in the file.
    const ScalarGrid mirrored = readNrrd(writeFile(
        "directions.nrrd", "NRRD0005\ntype: float\n" + kSizes +
                               "space: left-posterior-superior\nspace directions: (-0.5,0,0) (0,2,0) (0,0,4)\n"
                               "space origin: (1,2,3)\nencoding: raw\nendian: little\n\n" + payload));
    EXPECT_EQ(mirrored.spacing, glm::vec3(0.5f, 2.0f, 4.0f));
    EXPECT_EQ(mirrored.origin, glm::vec3(0.5f, 2.0f, 3.0f));
    EXPECT_EQ(mirrored.at(0, 0, 0), 1.0f);  // the file's sample i = 1, at x = 0.5
    EXPECT_EQ(mirrored.at(1, 2, 1), 10.0f);
}

TEST(NrrdReader, ReadsGzipAttachedAndDetachedWithSkips) {
    const std::string payload = encode(ramp<uint16_t>(3), true);
    const ScalarGrid attached = readNrrd(writeFile(
        "attached.nrrd", "NRRD0004\ntype: uint16\n" + kSizes + "encoding: gzip\nendian: big\n\n" + gzip(payload)));
    EXPECT_EQ(attached.at(1, 2, 1), 33.0f);

    writeFile("detached.raw.gz", gzip(payload));
    const ScalarGrid detached = readNrrd(writeFile(
        "detached.nhdr", "NRRD0004\ntype: uint16\n" + kSizes + "encoding: gz\nendian: big\ndata file: detached.raw.gz\n"));
    EXPECT_EQ(detached.values, attached.values);

    writeFile("skipped.raw", "first line\nsecond\nXYZ" + payload);
    const ScalarGrid skipped = readNrrd(writeFile(
        "skipped.nhdr", "NRRD0004\ntype: uint16\n" + kSizes +
                            "encoding: raw\nendian: big\nline skip: 2\nbyte skip: 3\ndatafile: skipped.raw\n"));
    EXPECT_EQ(skipped.values, attached.values);

    writeFile("tail.raw", "a header of some other tool" + payload);
    const ScalarGrid tail = readNrrd(writeFile(
        "tail.nhdr", "NRRD0004\ntype: uint16\n" + kSizes + "encoding: raw\nendian: big\nbyte skip: -1\ndata file: tail.raw\n"));
    EXPECT_EQ(tail.values, attached.values);
}

TEST(NrrdReader, BadVolumesGiveClearErrors) {
    const std::string floats = encode(ramp<float>(1.0f), false);
    const std::string good_tail = "encoding: raw\nendian: little\n\n" + floats;
    expectError(writeFile("magic.nrrd", "PNG\n" + kSizes), "not a NRRD file");
    expectError(writeFile("no_sizes.nrrd", "NRRD0004\ntype: float\ndimension: 3\n" + good_tail), "'sizes' is missing");
    expectError(writeFile("no_type.nrrd", "NRRD0004\n" + kSizes + good_tail), "'type' is missing");
    expectError(writeFile("no_encoding.nrrd", "NRRD0004\ntype: float\n" + kSizes + "endian: little\n\n" + floats),
                "'encoding' is missing");
    expectError(writeFile("no_endian.nrrd", "NRRD0004\ntype: float\n" + kSizes + "encoding: raw\n\n" + floats),
                "'endian' is required");
    expectError(writeFile("two_sizes.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 6\n" + good_tail),
                ":4: 'sizes' has 2 entries");
    expectError(writeFile("tiny.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 6 2\n" + good_tail),
                "size 1 of axis 0 is out of range");
    expectError(writeFile("dimension2.nrrd", "NRRD0004\ntype: float\ndimension: 2\nsizes: 4 3\n" + good_tail),
                ":3: dimension 2 is not supported");
    expectError(writeFile("int64.nrrd", "NRRD0004\ntype: int64\n" + kSizes + good_tail),
                ":2: sample type 'int64' is not supported");
    expectError(writeFile("ascii.nrrd", "NRRD0004\ntype: float\n" + kSizes + "encoding: ascii\n\n0 1 2\n"),
                ":5: encoding 'ascii' is not supported");
    expectError(writeFile("unknown.nrrd", "NRRD0004\ntype: float\ncolour: red\n" + kSizes + good_tail),
                ":3: unknown NRRD field 'colour'");
    expectError(writeFile("twice.nrrd", "NRRD0004\ntype: float\ntype: float\n" + kSizes + good_tail),
                ":3: field 'type' appears twice");
    expectError(writeFile("truncated.nrrd", "NRRD0004\ntype: float\n" + kSizes + "encoding: raw\nendian: little\n\n" +
                                                floats.substr(0, 40)),
                "has 40 bytes, 48 are needed");
    expectError(writeFile("truncated_gzip.nrrd", "NRRD0004\ntype: float\n" + kSizes +
                                                     "encoding: gzip\nendian: little\n\n" +
                                                     gzip(floats).substr(0, 20)),
                "payload decompresses to");
    std::string corrupt = gzip(floats);
    corrupt[12] = char(corrupt[12] ^ 0x5a);
    corrupt[13] = char(corrupt[13] ^ 0xff);
    expectError(writeFile("corrupt_gzip.nrrd",
                          "NRRD0004\ntype: float\n" + kSizes + "encoding: gzip\nendian: little\n\n" + corrupt),
                "is corrupt");
    expectError(writeFile("missing_data.nhdr", "NRRD0004\ntype: float\n" + kSizes +
                                                   "encoding: raw\nendian: little\ndata file: nowhere.raw\n"),
                "cannot open the data file");
    expectError(writeFile("oblique.nrrd", "NRRD0004\ntype: float\n" + kSizes +
                                              "space directions: (1,1,0) (0,1,0) (0,0,1)\n" + good_tail),
                "not along that axis");
    expectError(writeFile("zero_spacing.nrrd", "NRRD0004\ntype: float\n" + kSizes + "spacings: 1 0 1\n" + good_tail),
                "axis 1 has spacing 0");
    std::vector<float> with_nan = ramp<float>(1.0f);
    with_nan[7] = std::numeric_limits<float>::quiet_NaN();
    expectError(writeFile("nan.nrrd", "NRRD0004\ntype: float\n" + kSizes + "encoding: raw\nendian: little\n\n" +
                                          encode(with_nan, false)),
                "sample 1,0,1 is not finite");
    expectError(outputDir() / "does_not_exist.nrrd", "cannot open the file");
}
