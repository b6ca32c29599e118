// io_test.cpp - the volren readers and writers against files made by Teem,
// by hand and by libpng.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <png.h>
#include <teem/nrrd.h>
#include <turbojpeg.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/volume.h"
#include "io/image_writer.h"
#include "io/nrrd_reader.h"
#include "io/raw_reader.h"
#include "io/volume_checks.h"

#ifndef VOLREN_SOURCE_DIR
#define VOLREN_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;
using namespace volren;

namespace {

// Bytes a voxel of `type` takes in memory: 8 and 16 bits at their own width,
// the rest as 4-byte floats.
size_t held_bytes(VoxelType type) {
  switch (type) {
    case VoxelType::u8:
    case VoxelType::i8: return 1;
    case VoxelType::u16:
    case VoxelType::i16: return 2;
    default: return 4;
  }
}

// A fresh directory per test, removed afterwards.
class IoTest : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("volren_io_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_file(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

  fs::path dir_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct SaveOptions {
  const NrrdEncoding* encoding = nrrdEncodingRaw;
  bool detached = false;
  std::function<void(Nrrd*)> tweak;  // e.g. set spacings before saving
};

SaveOptions encoded(const NrrdEncoding* encoding, bool detached = false) {
  SaveOptions options;
  options.encoding = encoding;
  options.detached = detached;
  return options;
}

// Saves `values` as Teem type `type` with Teem itself, as other tools would.
void save_nrrd(const std::string& path, int type, std::vector<size_t> sizes,
               const std::vector<double>& values, const SaveOptions& options = {}) {
  std::vector<char> data(values.size() * nrrdTypeSize[type]);
  for (size_t i = 0; i < values.size(); ++i) nrrdDInsert[type](data.data(), i, values[i]);
  Nrrd* nrrd = nrrdNew();
  NrrdIoState* nio = nrrdIoStateNew();
  nio->encoding = options.encoding;
  nrrdIoStateSet(nio, nrrdIoStateDetachedHeader, options.detached);
  int failed =
      nrrdWrap_nva(nrrd, data.data(), type, static_cast<unsigned>(sizes.size()), sizes.data());
  if (!failed && options.tweak) options.tweak(nrrd);
  if (!failed) failed = nrrdSave(path.c_str(), nrrd, nio);
  nrrdIoStateNix(nio);
  nrrdNix(nrrd);
  if (failed) ADD_FAILURE() << "Teem could not save " << path << ": " << take_nrrd_error();
}

// The message of the InputError that `fn` must throw, checked to be one line.
std::string error_of(const std::function<void()>& fn, const std::string& where = "") {
  try {
    fn();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_FALSE(std::string(e.what()).empty());
    if (!where.empty()) {
      EXPECT_EQ(e.where(), where);
    }
    return e.what();
  }
  ADD_FAILURE() << "no InputError was thrown";
  return "";
}

std::string nrrd_error(const std::string& path) {
  return error_of([&] { read_nrrd(path); }, path);
}

std::vector<double> ramp(size_t n, double start, double step) {
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = start + step * static_cast<double>(i);
  return v;
}

// ---------------------------------------------------------------- NRRD types x encodings

struct TeemType {
  int nrrd_type;
  VoxelType type;
};

const TeemType kTeemTypes[] = {
    {nrrdTypeUChar, VoxelType::u8},   {nrrdTypeChar, VoxelType::i8},
    {nrrdTypeUShort, VoxelType::u16}, {nrrdTypeShort, VoxelType::i16},
    {nrrdTypeUInt, VoxelType::u32},   {nrrdTypeInt, VoxelType::i32},
    {nrrdTypeFloat, VoxelType::f32},  {nrrdTypeDouble, VoxelType::f64},
};

const NrrdEncoding* const kEncodings[] = {nrrdEncodingRaw, nrrdEncodingGzip, nrrdEncodingBzip2,
                                          nrrdEncodingAscii};

bool is_signed(VoxelType t) {
  return t != VoxelType::u8 && t != VoxelType::u16 && t != VoxelType::u32;
}

class NrrdRoundTrip
    : public IoTest,
      public testing::WithParamInterface<std::tuple<TeemType, const NrrdEncoding*>> {};

TEST_P(NrrdRoundTrip, ValuesShapeAndType) {
  const auto [teem, encoding] = GetParam();
  if (!encoding->available()) GTEST_SKIP() << "this Teem lacks " << encoding->name;
  const bool fractional = teem.type == VoxelType::f32 || teem.type == VoxelType::f64;
  const auto values = ramp(24, is_signed(teem.type) ? -30 : 0, fractional ? 0.25 : 3);
  const std::string file = path("v.nrrd");
  save_nrrd(file, teem.nrrd_type, {2, 3, 4}, values, encoded(encoding));
  const Volume v = read_nrrd(file);
  EXPECT_EQ(v.dims, (Index3{2, 3, 4}));
  EXPECT_EQ(v.source_type, teem.type);
  EXPECT_EQ(v.spacing, (std::array<double, 3>{1, 1, 1}));
  const std::vector<float> got = values_as_float(v);
  ASSERT_EQ(got.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(got[i], values[i]) << i;
  EXPECT_EQ(v.bytes(), got.size() * held_bytes(v.source_type));
  EXPECT_EQ(v.at(1, 2, 3), values.back());
}

std::string round_trip_name(
    const testing::TestParamInfo<std::tuple<TeemType, const NrrdEncoding*>>& info) {
  return std::string(voxel_type_name(std::get<0>(info.param).type)) + "_" +
         std::get<1>(info.param)->name;
}

INSTANTIATE_TEST_SUITE_P(AllTypes, NrrdRoundTrip,
                         testing::Combine(testing::ValuesIn(kTeemTypes),
                                          testing::ValuesIn(kEncodings)),
                         round_trip_name);

// ---------------------------------------------------------------- NRRD layout and spacing

TEST_F(IoTest, NrrdExtremeValuesOfEachIntegerType) {
  save_nrrd(path("u16.nrrd"), nrrdTypeUShort, {2}, {0, 65535});
  save_nrrd(path("i32.nrrd"), nrrdTypeInt, {2}, {-2147483648.0, 2147483647.0});
  EXPECT_EQ(values_as_float(read_nrrd(path("u16.nrrd"))), (std::vector<float>{0, 65535}));
  EXPECT_EQ(values_as_float(read_nrrd(path("i32.nrrd"))),
            (std::vector<float>{-2147483648.0f, 2147483647.0f}));
}

TEST_F(IoTest, NrrdOneAndTwoDimensionsGetUnitAxes) {
  save_nrrd(path("1d.nrrd"), nrrdTypeFloat, {5}, ramp(5, 0, 1));
  save_nrrd(path("2d.nrrd"), nrrdTypeFloat, {5, 2}, ramp(10, 0, 1));
  EXPECT_EQ(read_nrrd(path("1d.nrrd")).dims, (Index3{5, 1, 1}));
  EXPECT_EQ(read_nrrd(path("2d.nrrd")).dims, (Index3{5, 2, 1}));
}

TEST_F(IoTest, NrrdDetachedHeaderWrittenByTeem) {
  for (const NrrdEncoding* encoding : {nrrdEncodingRaw, nrrdEncodingGzip}) {
    const std::string header = path(std::string("d_") + encoding->name + ".nhdr");
    save_nrrd(header, nrrdTypeShort, {3, 2, 2}, ramp(12, -5, 1), encoded(encoding, true));
    const Volume v = read_nrrd(header);
    EXPECT_EQ(v.dims, (Index3{3, 2, 2}));
    EXPECT_EQ(values_as_float(v)[11], 6.0f) << encoding->name;
  }
  EXPECT_TRUE(fs::exists(path("d_raw.raw")));
}

TEST_F(IoTest, NrrdDetachedHeaderByHandBigEndian) {
  write_file("vol.raw", std::string("\x00\x01\x01\x00\xff\xff\x00\x00\x12\x34\x00\x02", 12));
  const std::string header = write_file("vol.nhdr",
                                        "NRRD0004\ntype: ushort\ndimension: 2\nsizes: 3 2\n"
                                        "endian: big\nencoding: raw\ndata file: vol.raw\n");
  const Volume v = read_nrrd(header);
  EXPECT_EQ(v.dims, (Index3{3, 2, 1}));
  EXPECT_EQ(values_as_float(v), (std::vector<float>{1, 256, 65535, 0, 0x1234, 2}));
}

// Skips before the data (a header over another format's file): line and
// byte skips, and a byte skip from the end (-1, left to Teem's own read);
// every reader, one rank's brick too, starts at the first voxel.
TEST_F(IoTest, NrrdSkipsBeforeTheData) {
  const std::string voxels("\x01\x02\x03\x04\x05\x06", 6);
  write_file("bytes.raw", std::string("JUNK!", 5) + voxels);
  write_file("lines.raw", std::string("a text header\nand more\n") + voxels);
  const std::string head = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 3 2 1\nencoding: raw\n";
  const std::string bytes = write_file("bytes.nhdr", head + "byte skip: 5\ndata file: bytes.raw\n");
  const std::string lines = write_file("lines.nhdr", head + "line skip: 2\ndata file: lines.raw\n");
  write_file("end.raw", std::string("JUNK!", 5) + voxels);
  const std::string end = write_file("end.nhdr", head + "byte skip: -1\ndata file: end.raw\n");
  const std::vector<float> expected{1, 2, 3, 4, 5, 6};
  for (const std::string& header : {bytes, lines, end}) {
    EXPECT_EQ(values_as_float(read_nrrd(header)), expected) << header;
    if (const std::optional<RawLayout> layout = nrrd_raw_layout(header)) {
      EXPECT_EQ(values_as_float(read_raw_region(*layout, {1, 1, 0}, {3, 2, 1}, "brick")), (std::vector<float>{5, 6}))
          << header;
    }
  }
  EXPECT_TRUE(nrrd_raw_layout(bytes).has_value());
  EXPECT_FALSE(nrrd_raw_layout(end).has_value());
}

TEST_F(IoTest, NrrdSpacingFromSpacings) {
  SaveOptions options;
  options.tweak = [](Nrrd* n) {
    n->axis[0].spacing = 0.5;
    n->axis[1].spacing = 2;
    n->axis[2].spacing = 3.25;
  };
  save_nrrd(path("s.nrrd"), nrrdTypeUChar, {2, 2, 2}, ramp(8, 0, 1), options);
  EXPECT_EQ(read_nrrd(path("s.nrrd")).spacing, (std::array<double, 3>{0.5, 2, 3.25}));
}

TEST_F(IoTest, NrrdSpacingFromSpaceDirections) {
  const std::string file =
      write_file("dirs.nrrd",
                 "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 1 1\nspace dimension: 3\n"
                 "space directions: (0,3,4) (0,0,2) (0.5,0,0)\nencoding: ascii\n\n1 2\n");
  const Volume v = read_nrrd(file);
  EXPECT_DOUBLE_EQ(v.spacing[0], 5.0);
  EXPECT_DOUBLE_EQ(v.spacing[1], 2.0);
  EXPECT_DOUBLE_EQ(v.spacing[2], 0.5);
}

TEST_F(IoTest, NrrdMissingOrNanSpacingIsOne) {
  const std::string file =
      write_file("nan.nrrd",
                 "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nspacings: 2 nan 3\n"
                 "encoding: ascii\n\n1\n");
  EXPECT_EQ(read_nrrd(file).spacing, (std::array<double, 3>{2, 1, 3}));
}

TEST_F(IoTest, NrrdNonPositiveSpacingIsAnError) {
  for (const char* spacings : {"1 0 1", "1 1 -2"}) {
    const std::string file = write_file(
        "bad.nrrd", std::string("NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nspacings: ") +
                        spacings + "\nencoding: ascii\n\n1\n");
    EXPECT_NE(nrrd_error(file).find("spacing"), std::string::npos) << spacings;
  }
}

// ---------------------------------------------------------------- the shared CT volume

std::string stent_path() {
  const char* env = std::getenv("VOLREN_STENT");
  return env && *env ? env : VOLREN_SOURCE_DIR "/../shared/data/stent.nrrd";
}

TEST(IoStent, ReadsTheRealCtVolume) {
  const std::string file = stent_path();
  if (!fs::exists(file))
    GTEST_SKIP() << "the stent volume is not at " << file << " (set VOLREN_STENT to its path)";
  const Volume v = read_nrrd(file);
  EXPECT_EQ(v.dims, (Index3{128, 128, 256}));
  EXPECT_EQ(v.source_type, VoxelType::i16);
  EXPECT_EQ(v.spacing, (std::array<double, 3>{1, 1, 1}));
  const ValueRange range = value_range_of(v);
  EXPECT_EQ(range.lo, 0.0);
  EXPECT_EQ(range.hi, 2000.0);
}

// ---------------------------------------------------------------- malformed NRRDs

TEST_F(IoTest, NrrdTruncatedGzip) {
  const std::string file = path("t.nrrd");
  save_nrrd(file, nrrdTypeFloat, {32, 32, 32}, ramp(32768, 0, 0.37), encoded(nrrdEncodingGzip));
  const std::string bytes = read_file(file);
  write_file("t.nrrd", bytes.substr(0, bytes.size() / 2));
  const std::string what = nrrd_error(file);
  EXPECT_NE(what.find("gzip"), std::string::npos) << what;
  EXPECT_NE(what.find("expected 131072 bytes"), std::string::npos) << what;
}

TEST_F(IoTest, NrrdTruncatedRaw) {
  const std::string file = path("t.nrrd");
  save_nrrd(file, nrrdTypeShort, {4, 4, 4}, ramp(64, 0, 1));
  const std::string bytes = read_file(file);
  write_file("t.nrrd", bytes.substr(0, bytes.size() - 28));
  EXPECT_EQ(nrrd_error(file), "truncated: expected 128 bytes of data, found 100");
}

TEST_F(IoTest, NrrdHeaderSizesLargerThanData) {
  const std::string head = "NRRD0004\ntype: float\ndimension: 2\nsizes: 4 4\n";
  const std::string ascii = write_file("a.nrrd", head + "encoding: ascii\n\n1 2 3\n");
  EXPECT_EQ(nrrd_error(ascii), "truncated: 6 bytes of ASCII data cannot hold 16 values of 4 bytes");
  const std::string ascii_short = write_file("b.nrrd", head + "encoding: ascii\n\n" + std::string(31, '1') + "\n");
  EXPECT_NE(nrrd_error(ascii_short).find("couldn't parse"), std::string::npos);  // enough bytes: Teem's error

  write_file("d.raw", std::string(12, '\0'));
  const std::string detached =
      write_file("d.nhdr", head + "endian: little\nencoding: raw\ndata file: d.raw\n");
  EXPECT_EQ(nrrd_error(detached), "truncated: expected 64 bytes of data, found 12");

  const std::string gzip = path("g.nrrd");
  save_nrrd(gzip, nrrdTypeFloat, {2, 2}, ramp(4, 0, 1), encoded(nrrdEncodingGzip));
  std::string bytes = read_file(gzip);
  bytes.replace(bytes.find("sizes: 2 2"), 10, "sizes: 4 4");
  write_file("g.nrrd", bytes);
  EXPECT_NE(nrrd_error(gzip).find("expected 64 bytes"), std::string::npos);
}

// Sizes that the encoded data cannot hold are an error before Teem
// allocates them: 150 bytes of gzip data asked for 1.2 GB (found by the
// fuzzer). Deflate expands at most 1032 times, hex takes two characters a byte.
TEST_F(IoTest, NrrdEncodedDataTooShortForItsSizesFailsBeforeAllocating) {
  for (const NrrdEncoding* encoding : {nrrdEncodingGzip, nrrdEncodingBzip2}) {
    const std::string file = path("c.nrrd");
    save_nrrd(file, nrrdTypeUShort, {2, 2, 2}, ramp(8, 0, 1), encoded(encoding));
    std::string bytes = read_file(file);
    bytes.replace(bytes.find("sizes: 2 2 2"), 12, "sizes: 3 27 7277777");
    write_file("c.nrrd", bytes);
    EXPECT_NE(nrrd_error(file).find(std::string("bytes of ") + encoding->name +
                                    " data cannot hold 589499937 values of 2 bytes"),
              std::string::npos)
        << encoding->name;
  }

  const std::string hex = write_file("h.nrrd", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 2 2\n"
                                               "endian: little\nencoding: hex\n\n" + std::string(30, '0') + "\n");
  EXPECT_EQ(nrrd_error(hex), "truncated: 31 bytes of hex data cannot hold 8 values of 2 bytes");
}

// All zeros compress close to deflate's limit, and still read: the bound
// above is deflate's, not a guess. bzip2 compresses them far past it, and
// they still read: past the bound its data is counted, not refused.
TEST_F(IoTest, NrrdZerosCompressedToTheExtremeStillRead) {
  for (const auto& [encoding, least_ratio] : {std::pair{nrrdEncodingGzip, 900.0}, std::pair{nrrdEncodingBzip2, 1032.0}}) {
    const std::string zeros = path("zeros.nrrd");
    save_nrrd(zeros, nrrdTypeUChar, {256, 256, 64}, std::vector<double>(256 * 256 * 64, 0.0), encoded(encoding));
    EXPECT_GT(256.0 * 256 * 64 / static_cast<double>(fs::file_size(zeros)), least_ratio) << encoding->name;
    const Volume v = read_nrrd(zeros);
    const std::vector<float> got = values_as_float(v);
    EXPECT_EQ(got.size(), 256u * 256 * 64);
    EXPECT_EQ(*std::max_element(got.begin(), got.end()), 0.0f);
  }
}

TEST_F(IoTest, NrrdAbsurdSizesFailFastWithoutAllocating) {
  const auto start = std::chrono::steady_clock::now();
  for (const NrrdEncoding* encoding : {nrrdEncodingRaw, nrrdEncodingGzip}) {
    const std::string file = write_file(
        "huge.nrrd", std::string("NRRD0004\ntype: double\ndimension: 3\n"
                                 "sizes: 100000 100000 100000\nendian: little\nencoding: ") +
                         encoding->name + "\n\nabc");
    EXPECT_NE(nrrd_error(file).find("exceed the limit"), std::string::npos);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST_F(IoTest, NrrdZeroSizeIsAnError) {
  const std::string file =
      write_file("z.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 0 4\nencoding: raw\n\n");
  EXPECT_NE(nrrd_error(file).find("size"), std::string::npos);
}

TEST_F(IoTest, NrrdGarbageAndEmptyFiles) {
  std::string garbage(4096, '\0');
  for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 7919) % 251);
  EXPECT_NE(nrrd_error(write_file("g.nrrd", garbage)).find("not a NRRD file"), std::string::npos);
  EXPECT_NE(nrrd_error(write_file("e.nrrd", "")).find("not a NRRD file"), std::string::npos);
  // Teem itself would read this plain text as a 3x2 image.
  EXPECT_NE(nrrd_error(write_file("t.txt", "1 2 3\n4 5 6\n")).find("not a NRRD"),
            std::string::npos);
  EXPECT_NE(nrrd_error(write_file("h.nrrd", "NRRD0004\ntype: float\n")).find("data file"),
            std::string::npos);
}

TEST_F(IoTest, NrrdMissingFileAndDirectory) {
  EXPECT_NE(nrrd_error(path("nope.nrrd")).find("No such file"), std::string::npos);
  EXPECT_NE(nrrd_error(dir_.string()).find("not a regular file"), std::string::npos);
  write_file("d.nhdr",
             "NRRD0004\ntype: float\ndimension: 1\nsizes: 2\nendian: little\n"
             "encoding: raw\ndata file: absent.raw\n");
  EXPECT_NE(nrrd_error(path("d.nhdr")).find("absent.raw"), std::string::npos);
}

TEST_F(IoTest, NrrdUnknownTypeInHeader) {
  const std::string file = write_file(
      "u.nrrd", "NRRD0004\ntype: quaternion\ndimension: 1\nsizes: 1\nencoding: raw\n\nx");
  EXPECT_NE(nrrd_error(file).find("quaternion"), std::string::npos);
}

TEST_F(IoTest, Nrrd64BitIntegersAreRejected) {
  save_nrrd(path("ll.nrrd"), nrrdTypeLLong, {2}, {1, 2});
  EXPECT_NE(nrrd_error(path("ll.nrrd")).find("64-bit integer"), std::string::npos);
}

// Sizes with `value_size` at `axis` and 2 elsewhere, and a Teem tweak
// that sets that axis's kind (the others left as given).
SaveOptions with_kind(unsigned axis, int kind) {
  SaveOptions o;
  o.tweak = [axis, kind](Nrrd* nrrd) { nrrd->axis[axis].kind = kind; };
  return o;
}
std::vector<double> zeros(const std::vector<size_t>& sizes) {
  size_t n = 1;
  for (size_t s : sizes) n *= s;
  return std::vector<double>(n, 0.0);
}

// An axis of values per voxel (kinds 3-vector, RGB-color, list, ...) is
// never space or time, wherever it stands: one error line, which says how
// to take a component.
TEST_F(IoTest, NrrdValueAxesAreNeitherSpaceNorTime) {
  int kinds_tried = 0;
  for (int kind = nrrdKindUnknown + 1; kind < nrrdKindLast; ++kind) {
    // (Debian's Teem 1.11 cannot write 3-gradient: its nrrdKindSize lacks it)
    if (nrrdKindIsDomain(kind) || kind == nrrdKind3Gradient) continue;
    const size_t values = nrrdKindSize(kind) ? nrrdKindSize(kind) : 3;  // a list: any size
    for (unsigned dim : {3u, 4u})
      for (unsigned axis = 0; axis < dim; ++axis) {
        std::vector<size_t> sizes(dim, 2);
        sizes[axis] = values;
        const std::string file = path("kind.nrrd");
        save_nrrd(file, nrrdTypeFloat, sizes, zeros(sizes), with_kind(axis, kind));
        const std::string e = error_of([&] { read_nrrd(file, 0); }, file);
        EXPECT_NE(e.find("axis " + std::to_string(axis) + " holds values per voxel"), std::string::npos)
            << airEnumStr(nrrdKind, kind) << " at axis " << axis << " of " << dim << ": " << e;
        EXPECT_NE(e.find("unu slice -a " + std::to_string(axis) + " -p 0"), std::string::npos) << e;
        EXPECT_NE(e.find(airEnumStr(nrrdKind, kind)), std::string::npos) << e;
      }
    ++kinds_tried;
  }
  EXPECT_EQ(kinds_tried, nrrdKindLast - 1 - 3 - 1);  // every kind but unknown, domain, space, time, 3-gradient
}

// A fourth axis is a time series when its kind is time, domain, space or
// none; time anywhere else is an error.
TEST_F(IoTest, NrrdTimeIsTheFourthAxisOnly) {
  const std::vector<size_t> sizes{2, 2, 2, 3};
  for (int kind : {nrrdKindTime, nrrdKindDomain, nrrdKindSpace, nrrdKindUnknown}) {
    save_nrrd(path("t.nrrd"), nrrdTypeFloat, sizes, zeros(sizes), with_kind(3, kind));
    EXPECT_EQ(nrrd_time_steps(path("t.nrrd")), 3) << airEnumStr(nrrdKind, kind);
  }
  for (unsigned axis = 0; axis < 3; ++axis) {
    std::vector<size_t> s(4, 2);
    save_nrrd(path("t.nrrd"), nrrdTypeFloat, s, zeros(s), with_kind(axis, nrrdKindTime));
    EXPECT_NE(error_of([&] { read_nrrd(path("t.nrrd"), 0); }).find("axis " + std::to_string(axis) + " is time"),
              std::string::npos);
  }
}

// "space directions" place the volume: their lengths are the spacing and
// their directions (made unit) the volume's axes in the world, for
// rotated, sheared, mirrored and swapped axes alike, whole or read by a
// rank (the raw layout); axis-aligned ones are exactly the identity, and
// directions that are not a basis are an error.
TEST_F(IoTest, NrrdSpaceDirectionsPlaceTheVolume) {
  using Directions = std::array<std::array<double, 3>, 3>;
  auto with_directions = [](const Directions& d) {
    SaveOptions o;
    o.tweak = [d](Nrrd* nrrd) {
      nrrdSpaceSet(nrrd, nrrdSpace3DRightHanded);
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 3; ++i) nrrd->axis[a].spaceDirection[i] = d[a][i];
    };
    return o;
  };
  const std::vector<size_t> sizes{2, 2, 2};
  const std::string file = path("oriented.nrrd");
  const double h = std::sqrt(0.5);
  const std::pair<const char*, Directions> placed[] = {
      {"rotated 45 degrees about z", {{{h, h, 0}, {-h, h, 0}, {0, 0, 1}}}},
      {"sheared", {{{1, 0, 0}, {0.5, 1, 0}, {0, 0, 2}}}},
      {"mirrored (LPS from RAS)", {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}},
      {"left-handed", {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}},
      {"axes swapped", {{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}}}};
  for (const auto& [name, d] : placed) {
    save_nrrd(file, nrrdTypeFloat, sizes, zeros(sizes), with_directions(d));
    for (const Volume& v : {read_nrrd(file), read_raw_region(*nrrd_raw_layout(file), {0, 0, 0}, {2, 2, 2}, file)}) {
      for (int a = 0; a < 3; ++a) {
        const double len = std::sqrt(d[a][0] * d[a][0] + d[a][1] * d[a][1] + d[a][2] * d[a][2]);
        EXPECT_NEAR(v.spacing[size_t(a)], len, 1e-12) << name;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(v.axes.col[size_t(a)][i], d[a][i] / len, 1e-12) << name << " axis " << a;
      }
      const double det = v.axes.determinant();
      const double expected_sign = std::string(name).find("handed") != std::string::npos ||
                                           std::string(name).find("swapped") != std::string::npos
                                       ? -1
                                       : 1;
      EXPECT_GT(det * expected_sign, 0) << name;
      EXPECT_FALSE(v.axes == Mat3{}) << name;
    }
  }
  save_nrrd(file, nrrdTypeFloat, sizes, zeros(sizes), with_directions({{{0.7, 0, 0}, {0, 1, 0}, {0, 0, 2}}}));
  EXPECT_TRUE(read_nrrd(file).axes == Mat3{});
  EXPECT_EQ(read_nrrd(file).spacing, (std::array<double, 3>{0.7, 1, 2}));
  save_nrrd(file, nrrdTypeFloat, sizes, zeros(sizes), with_directions({{{1, 0, 0}, {2, 0, 0}, {0, 0, 1}}}));
  EXPECT_NE(error_of([&] { read_nrrd(file); }, file).find("space directions are not a basis"), std::string::npos);
  save_nrrd(file, nrrdTypeFloat, sizes, zeros(sizes));  // no directions at all
  EXPECT_TRUE(read_nrrd(file).axes == Mat3{});
}

// A fourth axis is time: each step reads as its own volume.
TEST_F(IoTest, NrrdDimensionFourIsATimeSeries) {
  for (const NrrdEncoding* encoding : {nrrdEncodingRaw, nrrdEncodingGzip}) {
    save_nrrd(path("4d.nrrd"), nrrdTypeFloat, {2, 1, 1, 3}, {1, 2, 3, 4, 5, 6}, encoded(encoding));
    EXPECT_EQ(nrrd_time_steps(path("4d.nrrd")), 3);
    EXPECT_EQ(values_as_float(read_nrrd(path("4d.nrrd"), 0)), (std::vector<float>{1, 2}));
    EXPECT_EQ(values_as_float(read_nrrd(path("4d.nrrd"), 2)), (std::vector<float>{5, 6})) << encoding->name;
    EXPECT_NE(error_of([&] { read_nrrd(path("4d.nrrd"), 3); }).find("time step 3 is outside 0..2"), std::string::npos);
    const auto layout = nrrd_raw_layout(path("4d.nrrd"), 1);
    EXPECT_EQ(layout.has_value(), encoding == nrrdEncodingRaw);
    if (layout) {
      EXPECT_EQ(values_as_float(read_raw_region(*layout, {0, 0, 0}, {2, 1, 1}, "4d")), (std::vector<float>{3, 4}));
    }
  }
  save_nrrd(path("5d.nrrd"), nrrdTypeFloat, {1, 1, 1, 1, 2}, {1, 2});
  EXPECT_NE(nrrd_error(path("5d.nrrd")).find("dimension 5"), std::string::npos);
}

TEST_F(IoTest, NrrdNanAndInfAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  save_nrrd(path("nan.nrrd"), nrrdTypeFloat, {2, 2, 2}, {0, 1, 2, nan, 4, 5, 6, nan});
  save_nrrd(path("inf.nrrd"), nrrdTypeDouble, {2, 1, 1}, {-inf, 0});
  EXPECT_EQ(nrrd_error(path("nan.nrrd")),
            "2 voxel(s) are NaN or infinite, the first at x=1 y=1 z=0");
  EXPECT_NE(nrrd_error(path("inf.nrrd")).find("x=0 y=0 z=0"), std::string::npos);
}

TEST_F(IoTest, NrrdDataFromStandardInputOrDevicesIsRejected) {
  const std::string head =
      "NRRD0004\ntype: float\ndimension: 1\nsizes: 2\nendian: little\n"
      "encoding: raw\ndata file: ";
  EXPECT_NE(nrrd_error(write_file("s.nhdr", head + "-\n")).find("standard input"),
            std::string::npos);
  EXPECT_NE(nrrd_error(write_file("z.nhdr", head + "/dev/zero\n")).find("not a regular file"),
            std::string::npos);
  // A FIFO named as the data file, alone, in a LIST or through a format:
  // Teem would block opening it while it parses the header.
  const std::string fifo = path("data.fifo");
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& field : {std::string("data.fifo\n"), std::string("LIST\ndata.fifo\n"),
                                   std::string("data.fif%c 111 111 1\n")})
    EXPECT_NE(nrrd_error(write_file("f.nhdr", head + field)).find("not a regular file"), std::string::npos) << field;
  std::remove(fifo.c_str());
}

TEST(IoBiff, CondensesToTheMostSpecificLine) {
  EXPECT_EQ(condense_biff("[nrrd] nrrdLoad: trouble reading \"x\"\n"
                          "[nrrd] _nrrdFormatNRRD_read:\n"
                          "[nrrd] _nrrdEncodingGzip_read: expected 8 bytes but received 2\n"),
            "expected 8 bytes but received 2");
  EXPECT_EQ(condense_biff("[nrrd] f: g: bad \x01 byte\r\n"), "bad ? byte");
  EXPECT_FALSE(condense_biff("").empty());
}

// ---------------------------------------------------------------- raw volumes

template <class T>
std::string raw_bytes(const std::vector<double>& values, bool big_endian) {
  std::string out;
  for (double d : values) {
    const T v = static_cast<T>(d);
    std::string bytes(reinterpret_cast<const char*>(&v), sizeof v);
    if (big_endian != (std::endian::native == std::endian::big))
      std::reverse(bytes.begin(), bytes.end());
    out += bytes;
  }
  return out;
}

std::string raw_bytes(VoxelType type, const std::vector<double>& values, bool big_endian) {
  switch (type) {
    case VoxelType::u8:
      return raw_bytes<uint8_t>(values, big_endian);
    case VoxelType::i8:
      return raw_bytes<int8_t>(values, big_endian);
    case VoxelType::u16:
      return raw_bytes<uint16_t>(values, big_endian);
    case VoxelType::i16:
      return raw_bytes<int16_t>(values, big_endian);
    case VoxelType::u32:
      return raw_bytes<uint32_t>(values, big_endian);
    case VoxelType::i32:
      return raw_bytes<int32_t>(values, big_endian);
    case VoxelType::f32:
      return raw_bytes<float>(values, big_endian);
    case VoxelType::f64:
      return raw_bytes<double>(values, big_endian);
  }
  return "";
}

class RawRoundTrip : public IoTest,
                     public testing::WithParamInterface<std::tuple<VoxelType, bool>> {};

TEST_P(RawRoundTrip, ValuesShapeAndEndian) {
  const auto [type, big_endian] = GetParam();
  const auto values = ramp(24, is_signed(type) ? -12 : 1, type == VoxelType::f32 ? 0.5 : 5);
  const std::string file = write_file("v.raw", raw_bytes(type, values, big_endian));
  const Volume v = read_raw(file, {{4, 3, 2}, type, big_endian, {1, 2, 0.5}});
  EXPECT_EQ(v.dims, (Index3{4, 3, 2}));
  EXPECT_EQ(v.source_type, type);
  EXPECT_EQ(v.spacing, (std::array<double, 3>{1, 2, 0.5}));
  const std::vector<float> got = values_as_float(v);
  ASSERT_EQ(got.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(got[i], values[i]) << i;
  EXPECT_EQ(v.bytes(), got.size() * held_bytes(v.source_type));
}

INSTANTIATE_TEST_SUITE_P(AllTypes, RawRoundTrip,
                         testing::Combine(testing::Values(VoxelType::u8, VoxelType::i8,
                                                          VoxelType::u16, VoxelType::i16,
                                                          VoxelType::u32, VoxelType::i32,
                                                          VoxelType::f32, VoxelType::f64),
                                          testing::Bool()),
                         [](const testing::TestParamInfo<std::tuple<VoxelType, bool>>& info) {
                           return std::string(voxel_type_name(std::get<0>(info.param))) +
                                  (std::get<1>(info.param) ? "_big" : "_little");
                         });

TEST_F(IoTest, RawWrongSizeStatesBothSizes) {
  const std::string file = write_file("w.raw", std::string(1000, 'x'));
  EXPECT_EQ(error_of(
                [&] {
                  read_raw(file, {{64, 64, 64}, VoxelType::u16});
                },
                file),
            "file holds 1000 bytes but 64x64x64 uint16 needs 524288");
}

TEST_F(IoTest, RawBadDimsSpacingAndMissingFile) {
  const std::string file = write_file("w.raw", "x");
  EXPECT_NE(error_of([&] {
              read_raw(file, {{1, 0, 1}, VoxelType::u8});
            }).find("size 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_raw(file, {{100000, 100000, 100000}, VoxelType::u8});
            }).find("exceed the limit"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_raw(file, {{1, 1, 1}, VoxelType::u8, false, {1, 0, 1}});
            }).find("spacing 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_raw(path("none.raw"), {{1, 1, 1}, VoxelType::u8});
            }).find("No such file"),
            std::string::npos);
}

TEST_F(IoTest, RawNanIsRejected) {
  const std::string file =
      write_file("n.raw", raw_bytes(VoxelType::f32, {0, 0, 0, std::nan("")}, false));
  EXPECT_EQ(error_of(
                [&] {
                  read_raw(file, {{2, 1, 2}, VoxelType::f32});
                },
                file),
            "1 voxel(s) are NaN or infinite, the first at x=1 y=0 z=1");
}

TEST(IoRawNames, ParseVoxelTypeAndEndian) {
  for (const char* name :
       {"uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"})
    EXPECT_STREQ(voxel_type_name(parse_voxel_type(name, "--type")), name);
  EXPECT_EQ(
      error_of([] { parse_voxel_type("uint12", "--type"); }, "--type"),
      "unknown voxel type 'uint12' (use uint8|int8|uint16|int16|uint32|int32|float32|float64)");
  EXPECT_FALSE(parse_endian("little", "--endian"));
  EXPECT_TRUE(parse_endian("big", "--endian"));
  EXPECT_NE(error_of([] { parse_endian("middle", "--endian"); }, "--endian").find("little|big"),
            std::string::npos);
}

TEST(IoChecks, CheckFiniteCountsAndLocates) {
  Volume v;
  v.dims = {3, 2, 2};
  v.floats().assign(12, 1.0f);
  EXPECT_NO_THROW(check_finite(v, "v"));
  v.floats()[v.index(2, 1, 1)] = std::numeric_limits<float>::infinity();
  v.floats()[v.index(1, 0, 1)] = std::nanf("");
  EXPECT_EQ(error_of([&] { check_finite(v, "v"); }, "v"),
            "2 voxel(s) are NaN or infinite, the first at x=1 y=0 z=1");
}

// ---------------------------------------------------------------- PNG and float NRRD

struct PngFile {
  int width = 0, height = 0, bit_depth = 0, color_type = -1, channels = 0;
  std::vector<unsigned> samples;  // top row first
  unsigned at(int x, int y, int c) const { return samples[(y * width + x) * channels + c]; }
};

// Reads with plain libpng so that the test does not trust the writer's code.
PngFile read_png(const std::string& path) {
  PngFile out;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return out;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    return out;
  }
  png_init_io(png, file);
  png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.bit_depth = png_get_bit_depth(png, info);
  out.color_type = png_get_color_type(png, info);
  out.channels = png_get_channels(png, info);
  png_bytepp rows = png_get_rows(png, info);
  const int bytes = out.bit_depth / 8;
  for (int y = 0; y < out.height; ++y)
    for (int i = 0; i < out.width * out.channels; ++i)
      out.samples.push_back(bytes == 2 ? rows[y][2 * i] << 8 | rows[y][2 * i + 1] : rows[y][i]);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return out;
}

void set_pixel(Image& img, int x, int y, std::array<float, 4> rgba) {
  std::copy(rgba.begin(), rgba.end(), img.pixel(x, y));
}

TEST_F(IoTest, Png8BitOpaqueIsRgbTopRowFirstRounded) {
  Image img(2, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x) set_pixel(img, x, y, {0, 0, 0, 1});
  set_pixel(img, 0, 0, {100.4f / 255, 100.6f / 255, 1.5f, 1});  // bottom left
  set_pixel(img, 1, 2, {-0.5f, 0.5f, 1, 1});                    // top right
  write_png(path("o.png"), img, 8);
  const PngFile png = read_png(path("o.png"));
  ASSERT_EQ(png.width, 2);
  ASSERT_EQ(png.height, 3);
  EXPECT_EQ(png.bit_depth, 8);
  EXPECT_EQ(png.color_type, PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(png.at(0, 2, 0), 100u);
  EXPECT_EQ(png.at(0, 2, 1), 101u);
  EXPECT_EQ(png.at(0, 2, 2), 255u);
  EXPECT_EQ(png.at(1, 0, 0), 0u);
  EXPECT_EQ(png.at(1, 0, 1), 128u);
  EXPECT_EQ(png.at(1, 0, 2), 255u);
}

TEST_F(IoTest, Png8BitTranslucentIsStraightRgba) {
  Image img(2, 1);
  set_pixel(img, 0, 0, {0.25f, 0.1f, 0, 0.5f});
  set_pixel(img, 1, 0, {0, 0, 0, 0});
  write_png(path("t.png"), img, 8);
  const PngFile png = read_png(path("t.png"));
  ASSERT_EQ(png.color_type, PNG_COLOR_TYPE_RGBA);
  EXPECT_EQ(std::vector<unsigned>(png.samples.begin(), png.samples.end()),
            (std::vector<unsigned>{128, 51, 0, 128, 0, 0, 0, 0}));
}

TEST_F(IoTest, Png16Bit) {
  Image img(1, 2);
  set_pixel(img, 0, 0, {0.5f, 0, 1, 1});        // bottom
  set_pixel(img, 0, 1, {0.1f, 0.2f, 0, 0.4f});  // top
  write_png(path("s.png"), img, 16);
  const PngFile png = read_png(path("s.png"));
  ASSERT_EQ(png.bit_depth, 16);
  ASSERT_EQ(png.color_type, PNG_COLOR_TYPE_RGBA);
  auto q = [](float v) { return static_cast<unsigned>(v * 65535.0f + 0.5f); };
  EXPECT_EQ(png.at(0, 0, 0), q(0.1f / 0.4f));
  EXPECT_EQ(png.at(0, 0, 1), q(0.2f / 0.4f));
  EXPECT_EQ(png.at(0, 0, 3), q(0.4f));
  EXPECT_EQ(png.at(0, 1, 0), 32768u);
  EXPECT_EQ(png.at(0, 1, 2), 65535u);
  EXPECT_EQ(png.at(0, 1, 3), 65535u);
}

TEST_F(IoTest, PngErrors) {
  Image img(1, 1);
  const std::string bad = path("no/such/dir.png");
  EXPECT_NE(error_of([&] { write_png(bad, img, 8); }, bad).find("No such file"), std::string::npos);
  EXPECT_NE(error_of([&] { write_png(path("b.png"), img, 12); }).find("8 or 16"),
            std::string::npos);
  EXPECT_NE(error_of([&] { write_png(path("e.png"), Image(), 8); }).find("empty"),
            std::string::npos);
}

TEST_F(IoTest, PngInMemoryIsTheFile) {
  Image img(3, 2);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = 0.1f * static_cast<float>(i % 7);
  for (int bits : {8, 16}) {
    write_png(path("m.png"), img, bits);
    std::ifstream in(path("m.png"), std::ios::binary);
    const std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(encode_png(img, bits), file) << bits << " bits";
  }
  EXPECT_THROW(encode_png(Image(), 8), InputError);
}

TEST_F(IoTest, JpegDecodesToTheImageTopRowFirst) {
  Image img(32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) set_pixel(img, x, y, y < 8 ? std::array<float, 4>{0.8f, 0.2f, 0.1f, 1} : std::array<float, 4>{0.1f, 0.3f, 0.9f, 1});
  const std::vector<uint8_t> jpeg = encode_jpeg(img, 95);
  ASSERT_GT(jpeg.size(), 4u);
  EXPECT_EQ(jpeg[0], 0xff);
  EXPECT_EQ(jpeg[1], 0xd8);
  tjhandle tj = tjInitDecompress();
  int w = 0, h = 0, sub = 0, space = 0;
  ASSERT_EQ(tjDecompressHeader3(tj, jpeg.data(), jpeg.size(), &w, &h, &sub, &space), 0);
  EXPECT_EQ(w, 32);
  EXPECT_EQ(h, 16);
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  ASSERT_EQ(tjDecompress2(tj, jpeg.data(), jpeg.size(), rgb.data(), w, 0, h, TJPF_RGB, 0), 0);
  tjDestroy(tj);
  // Away from the edge between the halves: the top rows are the blue half (row 8 up).
  const uint8_t* top = &rgb[(2 * 32 + 4) * 3];
  const uint8_t* bottom = &rgb[(13 * 32 + 4) * 3];
  EXPECT_NEAR(top[2], 0.9 * 255, 6);
  EXPECT_NEAR(top[0], 0.1 * 255, 6);
  EXPECT_NEAR(bottom[0], 0.8 * 255, 6);
  EXPECT_NEAR(bottom[2], 0.1 * 255, 6);
  EXPECT_NE(error_of([&] { encode_jpeg(img, 0); }).find("1..100"), std::string::npos);
  EXPECT_THROW(encode_jpeg(Image(), 80), InputError);
}

TEST_F(IoTest, FloatNrrdIsPremultipliedTopRowFirst) {
  Image img(3, 2);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = 0.125f * static_cast<float>(i) - 1;
  const std::string file = path("f.nrrd");
  write_nrrd_float(file, img);
  Nrrd* nrrd = nrrdNew();
  ASSERT_EQ(nrrdLoad(nrrd, file.c_str(), nullptr), 0) << take_nrrd_error();
  EXPECT_EQ(nrrd->type, nrrdTypeFloat);
  ASSERT_EQ(nrrd->dim, 3u);
  EXPECT_EQ(nrrd->axis[0].size, 4u);
  EXPECT_EQ(nrrd->axis[1].size, 3u);
  EXPECT_EQ(nrrd->axis[2].size, 2u);
  EXPECT_EQ(nrrd->axis[0].kind, nrrdKindRGBAColor);
  const float* data = static_cast<const float*>(nrrd->data);
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < 12; ++i) EXPECT_EQ(data[row * 12 + i], img.pixel(0, 1 - row)[i]);
  nrrdNuke(nrrd);
  EXPECT_NE(read_file(file).find("encoding: raw"), std::string::npos);
}

TEST_F(IoTest, FloatNrrdUnwritablePath) {
  const std::string bad = path("no/such/dir.nrrd");
  EXPECT_FALSE(error_of([&] { write_nrrd_float(bad, Image(1, 1)); }, bad).empty());
}

}  // namespace

namespace volren {
namespace {

// The whole magic line is checked before Teem sees the file (Teem leaks on
// a mangled version, as the fuzzer found: tests/fuzz/regressions/fuzz_nrrd).
TEST_F(IoTest, NrrdMagicLineMustNameAVersion) {
  for (const char* header : {"NRRD000nan4\ntype: short\n", "NRRD0009\ntype: uchar\n", "NRRD\n", "NRRD0004"}) {
    const std::string p = write_file("magic.nrrd", header);
    EXPECT_NE(nrrd_error(p).find("its first line is not NRRD0001 to NRRD0005"), std::string::npos) << header;
  }
  const std::string ok =
      write_file("ok.nrrd", std::string("NRRD0001\ntype: uchar\ndimension: 3\nsizes: 2 1 1\nencoding: raw\n\n") +
                                std::string("\x01\x02", 2));
  EXPECT_EQ(values_as_float(read_nrrd(ok)), (std::vector<float>{1, 2}));
}

// A detached-data pattern goes to snprintf: anything but one integer
// conversion is refused (a "%n" crashed the reader; found by the fuzzer).
TEST_F(IoTest, NrrdDataFilePatternMustHoldOneIntegerConversion) {
  for (const char* pattern : {"s_%n.raw 0 1 1", "s_%s.raw 0 1 1", "s_%d_%d.raw 0 1 1", "s_%.raw 0 1 1"}) {
    const std::string p = write_file("pattern.nhdr", std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 2\n"
                                                                 "encoding: raw\ndata file: ") + pattern + " 2\n");
    EXPECT_NE(nrrd_error(p).find("one integer conversion"), std::string::npos) << pattern;
  }
}

// The range of a pattern is bounded before the loop: a step of LONG_MAX
// overflowed the index (found by the fuzzer), and LONG_MIN overflows labs.
TEST_F(IoTest, NrrdDataFileRangeOutOfBoundsIsOneError) {
  for (const char* range : {"2 9 9223372036854775807", "2 9 99999999999999999999", "-9223372036854775808 0 1",
                            "0 2199023255553 1", "0 9 -1", "0 9 0", "0 2000000 1"}) {
    const std::string p = write_file("range.nhdr", std::string("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 1 2\n"
                                                               "encoding: raw\ndata file: s_%02d.raw ") + range + " 2\n");
    EXPECT_NE(nrrd_error(p).find("data file: bad range"), std::string::npos) << range;
  }
}

}  // namespace
}  // namespace volren
