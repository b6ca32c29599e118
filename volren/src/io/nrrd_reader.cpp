#include "io/nrrd_reader.h"

#include <sys/stat.h>
#include <teem/biff.h>
#include <teem/nrrd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/decoded_size.h"
#include "io/raw_reader.h"
#include "io/volume_checks.h"

namespace volren {
namespace {

// Owns one Teem load, closing the data file that keepNrrdDataFileOpen leaves.
struct TeemLoad {
  Nrrd* nrrd = nrrdNew();
  NrrdIoState* nio = nrrdIoStateNew();
  TeemLoad(const TeemLoad&) = delete;
  TeemLoad& operator=(const TeemLoad&) = delete;
  TeemLoad() = default;
  ~TeemLoad() {
    if (nio->dataFile && nio->dataFile != stdin) std::fclose(nio->dataFile);
    nio->dataFile = nullptr;
    nrrdIoStateNix(nio);
    nrrdNuke(nrrd);
  }
};

struct TypeMatch {
  int nrrd_type;
  VoxelType type;
};

constexpr TypeMatch kTypes[] = {
    {nrrdTypeUChar, VoxelType::u8},   {nrrdTypeChar, VoxelType::i8},
    {nrrdTypeUShort, VoxelType::u16}, {nrrdTypeShort, VoxelType::i16},
    {nrrdTypeUInt, VoxelType::u32},   {nrrdTypeInt, VoxelType::i32},
    {nrrdTypeFloat, VoxelType::f32},  {nrrdTypeDouble, VoxelType::f64},
};

VoxelType voxel_type_of(int nrrd_type, const std::string& path) {
  for (const TypeMatch& m : kTypes)
    if (m.nrrd_type == nrrd_type) return m.type;
  const std::string name = airEnumStr(nrrdType, nrrd_type);
  if (nrrd_type == nrrdTypeLLong || nrrd_type == nrrdTypeULLong)
    throw InputError(path, "64-bit integer type '" + name +
                               "' is not supported (convert it to int, float or double)");
  throw InputError(path, "type '" + name + "' is not a supported scalar type");
}

// Spacing of one axis: "spacings", else the norm of its space direction, else 1.
double axis_spacing(const Nrrd* nrrd, unsigned axis) {
  double spacing = AIR_NAN, direction[NRRD_SPACE_DIM_MAX];
  const int status = nrrdSpacingCalculate(nrrd, axis, &spacing, direction);
  if (status == nrrdSpacingStatusNone || std::isnan(spacing)) return 1.0;
  return spacing;
}

// An axis of values per voxel (a vector's components, a colour's channels,
// a list, a placeholder stub) is never space or time. A kind left out
// (nrrdKindUnknown) may be either.
bool is_value_kind(int kind) { return kind != nrrdKindUnknown && !nrrdKindIsDomain(kind); }

// volren renders scalars on up to three axes of space and one of time, last.
void check_kinds(const Nrrd* nrrd, const std::string& path) {
  for (unsigned axis = 0; axis < nrrd->dim; ++axis) {
    const int kind = nrrd->axis[axis].kind;
    const std::string a = std::to_string(axis);
    if (is_value_kind(kind))
      throw InputError(path, "axis " + a + " holds values per voxel (kind " + airEnumStr(nrrdKind, kind) +
                                 "), and volren renders scalar volumes: take one component with `unu slice -a " + a +
                                 " -p 0`");
    if (kind == nrrdKindTime && axis != 3)
      throw InputError(path, "axis " + a + " is time, and volren takes time as the fourth axis only (`unu permute`)");
  }
}

// The world directions of the first three axes from "space directions",
// made unit (their lengths are the spacing): rotated, sheared and mirrored
// axes are the volume's placement. The identity when the header gives
// none. Three directions that are not a basis are an error.
Mat3 axes_of(const Nrrd* nrrd, const std::string& path) {
  if (nrrd->spaceDim != 3 || nrrd->dim < 3) return {};
  Mat3 axes;
  for (int a = 0; a < 3; ++a) {
    const double* d = nrrd->axis[a].spaceDirection;
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2])) return {};  // an axis without one
    axes.col[size_t(a)] = {d[0], d[1], d[2]};
  }
  double lengths = 1;
  for (const Vec3& c : axes.col) lengths *= length(c);
  if (!(std::abs(axes.determinant()) > 1e-6 * lengths))
    throw InputError(path, "space directions are not a basis (they span less than three dimensions)");
  for (int a = 0; a < 3; ++a) {
    Vec3& c = axes.col[size_t(a)];
    c = normalize(c);
    Vec3 e{};
    e[a] = 1;
    // Within 1e-6 of an axis (headers converted from DICOM carry such
    // noise): exactly the world's axis, as without directions.
    if (length(c - e) <= 1e-6) c = e;
  }
  return axes;
}

// Shape, spacing and type from a header; validates them all. A fourth axis
// is time (its kind time, domain, space or none): `steps` volumes of the
// first three axes' shape.
struct NrrdShape {
  Volume volume;  // no values
  int64_t steps = 1;
};

NrrdShape describe(const Nrrd* nrrd, const std::string& path) {
  if (nrrd->dim < 1 || nrrd->dim > 4)
    throw InputError(
        path, "dimension " + std::to_string(nrrd->dim) + " is not supported (need 1, 2, 3, or 4 with time last)");
  check_kinds(nrrd, path);
  NrrdShape shape;
  Volume& v = shape.volume;
  v.source_type = voxel_type_of(nrrd->type, path);
  v.dims = {1, 1, 1};  // for the axes a 1- or 2-D file lacks
  for (unsigned axis = 0; axis < std::min(nrrd->dim, 3u); ++axis) {
    v.dims[axis] = static_cast<int64_t>(nrrd->axis[axis].size);
    v.spacing[axis] = axis_spacing(nrrd, axis);
  }
  if (nrrd->dim == 4) shape.steps = static_cast<int64_t>(nrrd->axis[3].size);
  check_dims(v.dims, path);
  check_spacing(v.spacing, path);
  v.axes = axes_of(nrrd, path);
  return shape;
}

// Whether the `found` bytes of encoded data at `file`'s position can hold
// `elements` values of `size` bytes each. Raw data holds them as they are,
// hex in two characters a byte, and ascii in at least two characters a
// value (a digit and a separator). Deflate expands at most 1032 times (zlib's
// FAQ). bzip2 can expand over a million times: within deflate's bound it is
// taken on trust too, and past it the data is decoded once, without keeping
// it, to count.
bool may_hold(std::FILE* file, const NrrdEncoding* encoding, uint64_t found, uint64_t elements, uint64_t size) {
  using Wide = unsigned __int128;  // elements * size may not fit 64 bits
  const Wide bytes = Wide{elements} * size;
  const bool within_deflate = (Wide{found} + 1) * 1032 >= bytes;
  if (encoding == nrrdEncodingRaw) return found >= bytes;
  if (encoding == nrrdEncodingHex) return found >= 2 * bytes;
  if (encoding == nrrdEncodingAscii) return Wide{found} + 1 >= 2 * Wide{elements};
  if (encoding == nrrdEncodingGzip) return within_deflate;
  if (encoding == nrrdEncodingBzip2)
    return within_deflate || (bytes <= UINT64_MAX && bzip2_decoded_bytes(file, static_cast<uint64_t>(bytes)) >= bytes);
  return true;
}

// With a single data file Teem leaves it open after the header, positioned at
// the data: it must be a regular file and hold enough bytes for the sizes,
// checked before Teem allocates what the sizes say (a 150-byte gzip file
// asked for 1.2 GB; found by the fuzzer).
void check_data_file(const TeemLoad& header, const std::string& path) {
  std::FILE* file = header.nio->dataFile;
  if (!file) return;
  struct stat st {};
  if (fstat(fileno(file), &st) != 0 || !S_ISREG(st.st_mode))
    throw InputError(path, "the data file is not a regular file");
  const long start = std::ftell(file);
  const uint64_t found = start < 0 || start > st.st_size ? 0 : st.st_size - start;
  const uint64_t elements = nrrdElementNumber(header.nrrd), size = nrrdElementSize(header.nrrd);
  if (may_hold(file, header.nio->encoding, found, elements, size)) return;
  if (header.nio->encoding == nrrdEncodingRaw)
    throw InputError(path, "truncated: expected " + std::to_string(elements * size) + " bytes of data, found " +
                               std::to_string(found));
  throw InputError(path, "truncated: " + std::to_string(found) + " bytes of " + header.nio->encoding->name +
                             " data cannot hold " + std::to_string(elements) + " values of " +
                             std::to_string(size) + " bytes");
}

// Teem would also take PNG, PNM, VTK and plain text (any "1 2 3" file would
// pass as a volume), so we insist on the NRRD magic. The whole magic line:
// Teem leaks memory on a mangled version ("NRRD000x"), which the fuzzer found.
void check_magic(const std::string& path) {
  char magic[9] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(magic, sizeof magic);
  if (in.gcount() < 4 || std::memcmp(magic, "NRRD", 4) != 0)
    throw InputError(path, "not a NRRD file (it does not start with \"NRRD\")");
  const bool versioned = in.gcount() == sizeof magic && std::memcmp(magic, "NRRD000", 7) == 0 &&
                         magic[7] >= '1' && magic[7] <= '5' && (magic[8] == '\n' || magic[8] == '\r');
  if (!versioned) throw InputError(path, "not a NRRD file (its first line is not NRRD0001 to NRRD0005)");
}

void load(TeemLoad& teem, const std::string& path, bool with_data) {
  // nrrdLoad reads standard input for "-"; "./-" names the file.
  const std::string name = path == "-" ? "./-" : path;
  if (nrrdLoad(teem.nrrd, name.c_str(), teem.nio) == 0) return;
  const std::string context =
      with_data ? "reading " + std::string(teem.nio->encoding->name) + " data: " : "";
  throw InputError(path, context + take_nrrd_error());
}

// The detached data files a header names: one name, "LIST" and then one
// name a line, or "FORMAT min max step [subdim]". Teem opens them while it
// parses the header, before any check of ours could run.
// True when `f` has exactly one conversion of an int, %[flags][width](d|i|o|u|x|X|c), besides "%%".
bool one_integer_conversion(const std::string& f) {
  const auto in = [](const char* set, char c) { return c != '\0' && std::strchr(set, c) != nullptr; };
  int conversions = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%') continue;
    if (++i < f.size() && f[i] == '%') continue;
    while (i < f.size() && in("-+ 0#", f[i])) ++i;
    while (i < f.size() && f[i] >= '0' && f[i] <= '9') ++i;
    if (i >= f.size() || !in("diouxXc", f[i])) return false;
    ++conversions;
  }
  return conversions == 1;
}

std::vector<std::string> detached_file_names(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  while (std::getline(in, line) && !line.empty()) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos || (line.compare(0, colon, "data file") != 0 && line.compare(0, colon, "datafile") != 0))
      continue;
    std::istringstream value(line.substr(colon + 1));
    std::string first;
    value >> first;
    if (first == "LIST") {
      while (std::getline(in, line))
        if (!line.empty()) names.push_back(line);
    } else if (first.find('%') != std::string::npos) {
      // The pattern goes to snprintf (and to Teem's own): a "%n" or "%s" in it was a crash the fuzzer found.
      if (!one_integer_conversion(first))
        throw InputError(path, "data file: the pattern must hold one integer conversion such as %03d, not '" +
                                   printable(first) + "'");
      long lo = 0, hi = -1, step = 1;
      value >> lo >> hi >> step;
      // Bounded so that neither the count nor the loop below can overflow (a
      // step of LONG_MAX did; no labs: it overflows on LONG_MIN).
      constexpr long kMaxFiles = 1 << 20, kMaxIndex = 1L << 40;
      const auto bounded = [](long v) { return v >= -kMaxIndex && v <= kMaxIndex; };
      if (step == 0 || !bounded(lo) || !bounded(hi) || !bounded(step) || (hi - lo) / step >= kMaxFiles ||
          (hi - lo) / step < 0)
        throw InputError(path, "data file: bad range in '" + printable(line) + "'");
      for (long i = lo; step > 0 ? i <= hi : i >= hi; i += step) {
        char name[4096];
        std::snprintf(name, sizeof name, first.c_str(), static_cast<int>(i));
        names.push_back(name);
      }
    } else if (!first.empty()) {
      names.push_back(first);
    }
    break;
  }
  return names;
}

// Every detached data file must be a regular file: fopen blocks on a FIFO.
// Names are relative to the header's folder.
void check_detached_files(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  for (const std::string& name : detached_file_names(path)) {
    // "-" would make Teem read standard input, which could block for ever.
    if (name == "-") throw InputError(path, "data file '-' (standard input) is not supported");
    const std::string full = name[0] == '/' ? name : folder + "/" + name;
    struct stat st {};
    if (stat(full.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw InputError(path, "data file '" + printable(name) + "' is missing or not a regular file");
  }
}

// Reads the header only, so that nothing is allocated before the checks.
// `header` keeps Teem's state, with the data file open at the data.
NrrdShape read_header(const std::string& path, TeemLoad& header) {
  check_detached_files(path);
  nrrdIoStateSet(header.nio, nrrdIoStateSkipData, AIR_TRUE);
  nrrdIoStateSet(header.nio, nrrdIoStateKeepNrrdDataFileOpen, AIR_TRUE);
  load(header, path, false);
  NrrdShape shape = describe(header.nrrd, path);
  check_data_file(header, path);
  return shape;
}

NrrdShape read_header(const std::string& path) {
  TeemLoad header;
  return read_header(path, header);
}

void check_step(const NrrdShape& shape, int64_t step, const std::string& path) {
  if (step < 0 || step >= shape.steps)
    throw InputError(path, "time step " + std::to_string(step) + " is outside 0.." + std::to_string(shape.steps - 1));
}

// The line without its "[nrrd] " tag and leading "function: " prefixes.
std::string strip_prefixes(std::string line) {
  if (line.rfind('[', 0) == 0 && line.find("] ") != std::string::npos)
    line.erase(0, line.find("] ") + 2);
  for (;;) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos || colon == 0) break;
    if (line.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
        colon)
      break;
    line.erase(0, colon + 1);
    line.erase(0, line.find_first_not_of(" \t"));
  }
  return line;
}


}  // namespace

std::string condense_biff(const std::string& text) {
  // biff lists the outermost message first; the last non-empty one is the cause.
  std::istringstream lines(text);
  std::string line, best;
  while (std::getline(lines, line)) {
    line = strip_prefixes(line);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) best = line;
  }
  return best.empty() ? "Teem reported an unknown error" : printable(best, 300);
}

std::string take_nrrd_error() {
  char* text = biffGetDone(NRRD);
  std::string message = condense_biff(text ? text : "");
  std::free(text);
  return message;
}

int64_t nrrd_time_steps(const std::string& path) {
  check_input_file(path);
  check_magic(path);
  return read_header(path).steps;
}

std::optional<RawLayout> nrrd_raw_layout(const std::string& path, int64_t step) {
  check_input_file(path);
  check_magic(path);
  TeemLoad header;
  const NrrdShape shape = read_header(path, header);  // every check a full read makes of the header
  check_step(shape, step, path);
  const Volume& v = shape.volume;
  std::FILE* data = header.nio->dataFile;
  if (header.nio->encoding != nrrdEncodingRaw || !data || header.nio->dataFNArr->len > 1) return std::nullopt;
  // Teem leaves the data file past the line and byte skips; a byte skip from
  // the end (-1) and per-file skips are left to Teem's own read.
  if (header.nio->byteSkip < 0 || header.nio->dataFSkip) return std::nullopt;
  RawLayout layout;
  layout.path = header.nio->dataFNArr->len == 1 ? std::string(header.nio->dataFN[0]) : path;
  if (header.nio->dataFNArr->len == 1 && layout.path[0] != '/' && header.nio->path)
    layout.path = std::string(header.nio->path) + "/" + layout.path;
  const uint64_t step_bytes = static_cast<uint64_t>(v.voxel_count()) * nrrdElementSize(header.nrrd);
  layout.offset = static_cast<uint64_t>(std::ftell(data)) + static_cast<uint64_t>(step) * step_bytes;
  layout.format = {v.dims, v.source_type, header.nrrd->type != nrrdTypeChar && header.nrrd->type != nrrdTypeUChar &&
                                              header.nio->endian == airEndianBig,
                   v.spacing, v.axes};
  return layout;
}

Volume read_nrrd(const std::string& path, int64_t step) {
  // Raw voxels are read straight into the volume, not through Teem's copy.
  if (const std::optional<RawLayout> layout = nrrd_raw_layout(path, step))
    return read_raw_region(*layout, {0, 0, 0}, layout->format.dims, path);
  check_input_file(path);
  check_magic(path);
  const NrrdShape shape = read_header(path);
  check_step(shape, step, path);
  Volume v = shape.volume;
  TeemLoad full;
  load(full, path, true);
  const size_t voxels = static_cast<size_t>(v.voxel_count());
  if (nrrdElementNumber(full.nrrd) != voxels * static_cast<size_t>(shape.steps))
    throw InputError(path, "the file changed while it was read");
  const VoxelType type = voxel_type_of(full.nrrd->type, path);
  v.values = values_for(type, voxels);
  const char* first = static_cast<const char*>(full.nrrd->data) + voxels * static_cast<size_t>(step) * nrrdElementSize(full.nrrd);
  store_voxels(first, type, voxels, v.values, 0);
  check_finite(v, path);
  return v;
}

}  // namespace volren
