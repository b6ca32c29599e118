#include "app/rank_volume.h"

#include <cstring>
#include <optional>

#include "core/error.h"
#include "core/timing.h"
#include "io/nrrd_reader.h"
#include "io/raw_reader.h"
#include "io/volume_checks.h"
#include "parallel/partition.h"
#include "render/camera.h"
#include "render/empty_space.h"
#include "render/slice_renderer.h"

namespace volren {

namespace {

// Tags of the scatter's messages (the compositing strategies use 1..63).
enum ScatterTag { kGeometry = 1000, kRegion = 1001 };

// The layout of a raw file or raw-encoded NRRD, which a rank can read a
// brick of; nullopt for everything else.
std::optional<RawLayout> raw_layout_of(const SceneOptions& so) {
  if (so.input.empty()) return std::nullopt;
  return so.raw ? raw_file_layout(so.input, *so.raw) : nrrd_raw_layout(so.input, so.step);
}

// What every rank must know of a volume only rank 0 read.
struct SceneGeometry {
  int64_t dims[3];
  double spacing[3];
  double axes[3][3];  // VolumeGeometry::axes, by columns
  double range_lo, range_hi;
};

template <typename T>
Message bytes_of(const T& value) {
  Message m(sizeof value);
  std::memcpy(m.data(), &value, sizeof value);
  return m;
}

// A brick as a message: its voxel type on disk, then its voxels at the width
// they are held in.
Message brick_message(const Volume& v) {
  // The receiver makes its storage from the type: the two must agree.
  if (v.values.index() != values_for(v.source_type, 0).index())
    throw std::logic_error("scatter: a brick not held as its voxel type is");
  const int32_t type = static_cast<int32_t>(v.source_type);
  Message m(sizeof type + v.bytes());
  std::memcpy(m.data(), &type, sizeof type);
  std::visit([&](const auto& values) { std::memcpy(m.data() + sizeof type, values.data(), v.bytes()); }, v.values);
  return m;
}

Volume brick_of_message(const Message& m, const Brick& b) {
  Volume v;
  for (int a = 0; a < 3; ++a) v.dims[a] = b.tex_hi[a] - b.tex_lo[a];
  int32_t type = 0;
  if (m.size() < sizeof type) throw std::runtime_error("scatter: brick message of the wrong size");
  std::memcpy(&type, m.data(), sizeof type);
  if (type < 0 || type > static_cast<int32_t>(VoxelType::f64)) throw std::runtime_error("scatter: unknown voxel type");
  v.source_type = static_cast<VoxelType>(type);
  v.values = values_for(v.source_type, static_cast<size_t>(v.voxel_count()));
  if (m.size() != sizeof type + v.bytes()) throw std::runtime_error("scatter: brick message of the wrong size");
  std::visit([&](auto& values) { std::memcpy(values.data(), m.data() + sizeof type, v.bytes()); }, v.values);
  return v;
}

// Rank 0 sends every other rank its brick of `whole`; the others receive
// theirs. Returns this rank's brick.
Volume scatter_bricks(const Volume* whole, const std::vector<Brick>& bricks, Transport& t) {
  if (t.rank() == 0) {
    for (int r = 1; r < t.size(); ++r) {
      const Brick& b = bricks[static_cast<size_t>(r)];
      t.send(r, kRegion, brick_message(extract_region(*whole, b.tex_lo, b.tex_hi)));
    }
    return extract_region(*whole, bricks[0].tex_lo, bricks[0].tex_hi);
  }
  return brick_of_message(t.receive(0, kRegion), bricks[static_cast<size_t>(t.rank())]);
}

// The grid and bricks of `rv.whole` for this camera and rank count.
void cut_into_bricks(RankVolume& rv, const Options& o, int ranks) {
  rv.settings.max_ray_stretch = Camera(o.view, rv.whole).max_ray_stretch();
  rv.settings.frame_stretch = rv.whole.frame_stretch();
  rv.grid = rank_grid(rv.whole.dims, ranks);
  rv.bricks = split_into_bricks(rv.whole, rv.grid, rv.settings.ghost_voxels());
}

// Every rank's visible blocks of `part` (its voxels: `region`, or none).
std::vector<VoxelBox> visible_on_every_rank(const RankVolume& rv, const Brick& part, const Volume* region,
                                            MpiSession& mpi) {
  std::vector<int64_t> mine;
  if (region)
    for (const Block& b : drawn_blocks(rv.whole, part, *region, rv.scene.tf, rv.scene.range, rv.settings, false).visible)
      mine.insert(mine.end(), {b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]});
  const std::vector<int64_t> all = mpi.all_gather(mine);
  std::vector<VoxelBox> boxes(all.size() / 6);
  for (size_t i = 0; i < boxes.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      boxes[i].lo[a] = all[6 * i + static_cast<size_t>(a)];
      boxes[i].hi[a] = all[6 * i + 3 + static_cast<size_t>(a)];
    }
  return boxes;
}

// --partition work on several ranks: replaces the grid's bricks with the
// k-d tree's, from the visible blocks of `part` that this rank holds. Not
// without empty-space skipping (every voxel is drawn: the grid is balanced),
// nor where no k-d tree leaves every rank room (the grid stays).
void partition_by_visible_work(RankVolume& rv, const Options& o, const Brick& part, const Volume* region,
                               MpiSession& mpi) {
  const int ranks = mpi.transport().size();
  if (o.partition != Partition::work || ranks == 1 || !rv.settings.skip_empty) return;
  std::vector<Brick> bricks = partition_by_work(rv.whole, ranks, visible_on_every_rank(rv, part, region, mpi),
                                                rv.settings.ghost_voxels());
  if (bricks.empty()) return;
  rv.partition = Partition::work;
  rv.bricks = std::move(bricks);
}

// Raw data: each rank reads its brick; the range is agreed with MPI.
void read_own_brick(RankVolume& rv, const Options& o, const RawLayout& layout, const std::string& input,
                    MpiSession& mpi) {
  rv.whole = {layout.format.dims, layout.format.spacing, layout.format.axes};
  rv.scene.description += " " + dims_text(rv.whole.dims) + " " + voxel_type_name(layout.format.type);
  cut_into_bricks(rv, o, mpi.transport().size());
  const Brick first = rv.bricks[static_cast<size_t>(mpi.transport().rank())];
  const auto start = Clock::now();
  rv.region = read_raw_region(layout, first.tex_lo, first.tex_hi, input);
  rv.scene.read_ms = ms_since(start);
  rv.read_brick_only = true;
  const auto range_start = Clock::now();
  if (o.scene.range) {
    rv.scene.range = {(*o.scene.range)[0], (*o.scene.range)[1]};
  } else {
    // Ghost voxels belong to a neighbour's brick too, so the union is exact.
    const ValueRange local = value_range_of(rv.region);
    rv.scene.range = {mpi.min_over_ranks(local.lo), mpi.max_over_ranks(local.hi)};
  }
  rv.scene.range_ms = ms_since(range_start);
  const auto partition_start = Clock::now();
  partition_by_visible_work(rv, o, first, &rv.region, mpi);
  const Brick& mine = rv.bricks[static_cast<size_t>(mpi.transport().rank())];
  if (mine.tex_lo != first.tex_lo || mine.tex_hi != first.tex_hi) {
    rv.region = Volume{};  // before the read: one brick at a time
    rv.region = read_raw_region(layout, mine.tex_lo, mine.tex_hi, input);
  }
  rv.partition_ms = ms_since(partition_start);
}

// Everything else: rank 0 loads the scene and scatters geometry and bricks.
void receive_brick_from_root(RankVolume& rv, const Options& o, const SceneOptions& first, MpiSession& mpi) {
  Transport& t = mpi.transport();
  SceneGeometry g{};
  if (t.rank() == 0) {
    rv.scene = load_scene(first);
    rv.whole = VolumeGeometry::of(rv.scene.volume);
    g = {{rv.whole.dims[0], rv.whole.dims[1], rv.whole.dims[2]},
         {rv.whole.spacing[0], rv.whole.spacing[1], rv.whole.spacing[2]},
         {},
         rv.scene.range.lo,
         rv.scene.range.hi};
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) g.axes[c][r] = rv.whole.axes.col[size_t(c)][r];
    for (int r = 1; r < t.size(); ++r) t.send(r, kGeometry, bytes_of(g));
  } else {
    const Message m = t.receive(0, kGeometry);
    if (m.size() != sizeof g) throw std::runtime_error("scatter: geometry message of the wrong size");
    std::memcpy(&g, m.data(), sizeof g);
    rv.whole = {{g.dims[0], g.dims[1], g.dims[2]}, {g.spacing[0], g.spacing[1], g.spacing[2]}, {}};
    for (int c = 0; c < 3; ++c) rv.whole.axes.col[size_t(c)] = {g.axes[c][0], g.axes[c][1], g.axes[c][2]};
    rv.scene.range = {g.range_lo, g.range_hi};
  }
  cut_into_bricks(rv, o, t.size());
  const auto partition_start = Clock::now();
  const Brick everything = brick_of(rv.whole, {0, 0, 0}, rv.whole.dims, 0, {0, 0, 0}, rv.whole.dims);
  partition_by_visible_work(rv, o, everything, t.rank() == 0 ? &rv.scene.volume : nullptr, mpi);
  rv.partition_ms = ms_since(partition_start);
  rv.region = scatter_bricks(t.rank() == 0 ? &rv.scene.volume : nullptr, rv.bricks, t);
  rv.region.spacing = rv.whole.spacing;
  rv.region.axes = rv.whole.axes;
  rv.scene.volume = Volume{};  // only the brick is kept
}

}  // namespace

RankVolume load_rank_volume(const Options& o, MpiSession& mpi) {
  const SceneOptions first = options_for_step(o.scene, 0);
  RankVolume rv{LoadedScene{Volume{}, ValueRange{}, transfer_function_for(o.scene), first.input}, {}, o.render, {},
                Partition::grid, {}, 0, {}, false};
  if (const std::optional<RawLayout> layout = raw_layout_of(first))
    read_own_brick(rv, o, *layout, first.input, mpi);
  else
    receive_brick_from_root(rv, o, first, mpi);
  return rv;
}

RankVolume load_whole_volume(const Options& o) {
  const SceneOptions first = options_for_step(o.scene, 0);
  RankVolume rv{load_scene(first), {}, o.render, {1, 1, 1}, Partition::grid, {}, 0, {}, false};
  rv.whole = VolumeGeometry::of(rv.scene.volume);
  rv.settings.frame_stretch = rv.whole.frame_stretch();
  rv.bricks = {whole_volume_scene(rv.scene.volume, rv.scene.range, rv.scene.tf).brick};
  rv.region = std::move(rv.scene.volume);
  return rv;
}

Volume load_step_region(const SceneOptions& step, const RankVolume& rv, MpiSession& mpi) {
  Transport& t = mpi.transport();
  const Brick& mine = rv.bricks[static_cast<size_t>(t.rank())];
  if (const auto layout = raw_layout_of(step)) return read_raw_region(*layout, mine.tex_lo, mine.tex_hi, step.input);
  const Volume whole = t.rank() == 0 ? load_volume(step) : Volume{};
  Volume v = scatter_bricks(t.rank() == 0 ? &whole : nullptr, rv.bricks, t);
  v.spacing = rv.whole.spacing;
  return v;
}

}  // namespace volren
