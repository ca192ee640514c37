#include "bench/yardstick.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>

#include "accel/accel_kinds.h"
#include "accel/embree_scene.h"
#include "bench/agreement.h"
#include "bench/embree_frames.h"
#include "core/cpu_clock.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/renderer.h"
#include "scene/scene_file.h"

namespace raycast {
namespace {

// The linear list checks our BVH on every k-th ray, k chosen so that it makes at most this many
// ray-shape tests (about ten seconds): on a million triangles that is still a thousand rays.
constexpr double kLinearTestBudget = 4e9;

// The frame kinds, in the order of the table and of each pass.
constexpr const char* kBvhQuery = "bvh query";
constexpr const char* kBvhPackets = "bvh packets 4x2";
constexpr const char* kEmbreeHigh = "embree rtcIntersect1 high";
constexpr const char* kEmbreeMedium = "embree rtcIntersect1 medium";
constexpr const char* kEmbree8 = "embree rtcIntersect8 4x2 high";
constexpr const char* kEmbree16 = "embree rtcIntersect16 4x4 high";
constexpr const char* kBvhRenderer = "bvh renderer";
constexpr const char* kEmbreeRenderer = "embree renderer (--accel embree)";
constexpr const char* kBvhBuild = "bvh";
constexpr const char* kEmbreeMediumBuild = "embree medium";
constexpr const char* kEmbreeHighBuild = "embree high";

// Our query frame: each pixel's ray made (a row's rays together, as the renderer makes them),
// queried, and its shape and t stored.
void query_frame(const Accelerator& structure, const ImageRays& rays, std::vector<ClosestShape>& out) {
  out.resize(std::size_t(rays.width) * std::size_t(rays.height));
  Ray made[ImageRays::kRowRays];
  for (int y = 0; y < rays.height; ++y)
    for (int x0 = 0; x0 < rays.width; x0 += ImageRays::kRowRays) {
      const int count = std::min(ImageRays::kRowRays, rays.width - x0);
      rays.row_rays(x0, y, 1, count, made);
      for (int k = 0; k < count; ++k)
        out[std::size_t(y) * std::size_t(rays.width) + std::size_t(x0 + k)] = structure.closest_shape(made[k], {});
    }
}

// The same through our BVH's packet traversal, on Embree's rtcIntersect8 tiles: 4x2 pixels, row by
// row (closest_shapes traces each tile's rays as one packet).
void packet_query_frame(const Accelerator& structure, const ImageRays& rays, std::vector<ClosestShape>& out) {
  constexpr int kTileWidth = 4, kTileHeight = 2;
  out.resize(std::size_t(rays.width) * std::size_t(rays.height));
  for (int tile_y = 0; tile_y < rays.height; tile_y += kTileHeight) {
    for (int tile_x = 0; tile_x < rays.width; tile_x += kTileWidth) {
      Ray tile[kTileWidth * kTileHeight];
      std::size_t pixel[kTileWidth * kTileHeight];
      std::size_t count = 0;
      const int width = std::min(kTileWidth, rays.width - tile_x);
      for (int y = tile_y; y < std::min(tile_y + kTileHeight, rays.height); ++y) {
        rays.row_rays(tile_x, y, 1, width, tile + count);
        for (int x = tile_x; x < tile_x + width; ++x)
          pixel[count++] = std::size_t(y) * std::size_t(rays.width) + std::size_t(x);
      }
      ClosestShape found[kTileWidth * kTileHeight];
      structure.closest_shapes(tile, count, {}, found);
      for (std::size_t i = 0; i < count; ++i) out[pixel[i]] = found[i];
    }
  }
}

// Our BVH's answers against the linear list's on every k-th ray, bit for bit: a ValidationError
// at the first that differs.
void check_against_linear(const Scene& scene, const ImageRays& rays, const std::vector<ClosestShape>& answers,
                          YardstickResult& result) {
  const BuiltAccelerator linear = build_accelerator(AccelKind::kLinear, scene.shapes);
  const double rays_total = double(answers.size());
  const auto stride =
      std::size_t(std::max(1.0, std::ceil(rays_total * double(scene.shapes.size()) / kLinearTestBudget)));
  for (std::size_t i = 0; i < answers.size(); i += stride) {
    const int x = int(i % std::size_t(rays.width)), y = int(i / std::size_t(rays.width));
    const ClosestShape expected = linear.structure->closest_shape(rays.ray(x, y), {});
    const ClosestShape& got = answers[i];
    ++result.linear_rays;
    if (expected.found != got.found ||
        (expected.found && (expected.shape_index != got.shape_index || expected.t != got.t)))
      throw ValidationError(result.scene + ": bvh disagrees with the linear list at pixel " + std::to_string(x) + "," +
                            std::to_string(y) + " (from the bottom)");
  }
}

// Pixels where an Embree frame's answer is another than our BVH's: a hit against a miss, or
// another shape at another t (another shape at the same t, within 1e-4, is the same surface:
// a neighbouring triangle across a shared edge, or two faces at a box's edge).
int embree_disagreements(const EmbreeScene& embree, const std::vector<EmbreeRawHit>& frame,
                         const std::vector<ClosestShape>& bvh) {
  int differ = 0;
  for (std::size_t i = 0; i < bvh.size(); ++i) {
    const bool hit = frame[i].geom_id != RTC_INVALID_GEOMETRY_ID;
    if (hit != bvh[i].found) {
      ++differ;
    } else if (hit && embree.scene_index(frame[i].geom_id, frame[i].prim_id) != bvh[i].shape_index &&
               std::abs(double(frame[i].t) - bvh[i].t) > 1e-4 * std::abs(bvh[i].t)) {
      ++differ;
    }
  }
  return differ;
}

TimedKind& kind_named(std::vector<TimedKind>& kinds, const std::string& name) {
  for (TimedKind& kind : kinds)
    if (kind.name == name) return kind;
  kinds.push_back(TimedKind{name, {}, {}, 0});
  return kinds.back();
}

const TimedKind* find_kind(const std::vector<TimedKind>& kinds, const std::string& name) {
  for (const TimedKind& kind : kinds)
    if (kind.name == name) return &kind;
  return nullptr;
}

// One timed run of work into kind: wall time and the CPU time clock tells.
void time_into(TimedKind& kind, double (*clock)(), const std::function<void()>& work) {
  const double cpu_start = clock();
  const Stopwatch wall;
  work();
  kind.wall_ms.push_back(wall.elapsed_ms());
  kind.cpu_ms.push_back(clock() - cpu_start);
}

double median_of(const std::vector<TimedKind>& kinds, const std::string& name) {
  const TimedKind* kind = find_kind(kinds, name);
  return kind && !kind->wall_ms.empty() ? median(kind->wall_ms) : 0;
}

// One timed Embree build of the scene at quality, into result's builds.
void embree_build(const Scene& scene, const char* name, RTCBuildQuality quality, YardstickResult& result) {
  const EmbreeScene embree(scene.shapes, {quality, nullptr});
  kind_named(result.builds, name).wall_ms.push_back(embree.build_ms());
  kind_named(result.builds, name).cpu_ms.push_back(embree.build_cpu_ms());
}

}  // namespace

YardstickResult measure_yardstick(const std::string& scene_path, int passes) {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(scene_path, warnings);
  YardstickResult result;
  result.scene = scene_path;
  result.width = scene.width;
  result.height = scene.height;
  result.shapes = scene.shapes.size();
  const ImageRays rays = scene.camera.image_rays(scene.width, scene.height);

  // Validate: our BVH against the linear list, Embree's frames against our BVH.
  const BuiltAccelerator bvh = build_accelerator(AccelKind::kBvh, scene.shapes);
  const BuiltAccelerator embree_accel = build_accelerator(AccelKind::kEmbree, scene.shapes);
  const EmbreeScene high(scene.shapes, {RTC_BUILD_QUALITY_HIGH, nullptr});
  const EmbreeScene medium(scene.shapes, {RTC_BUILD_QUALITY_MEDIUM, nullptr});
  result.embree_native_ray16 = embree_native_ray16(high);
  std::vector<ClosestShape> ours;
  query_frame(*bvh.structure, rays, ours);
  for (const ClosestShape& answer : ours) result.hit_pixels += answer.found;
  check_against_linear(scene, rays, ours, result);
  std::vector<ClosestShape> packets;
  packet_query_frame(*bvh.structure, rays, packets);
  for (std::size_t i = 0; i < ours.size(); ++i)
    if (packets[i].found != ours[i].found ||
        (ours[i].found && (packets[i].shape_index != ours[i].shape_index || packets[i].t != ours[i].t)))
      throw ValidationError(scene_path + ": bvh's packets disagree with its one-ray query at pixel " +
                            std::to_string(i % std::size_t(rays.width)) + "," +
                            std::to_string(i / std::size_t(rays.width)));
  struct EmbreeKind {
    const char* name;
    const EmbreeScene* embree;
    int packet;
  };
  const EmbreeKind embree_kinds[] = {
      {kEmbreeHigh, &high, 1}, {kEmbreeMedium, &medium, 1}, {kEmbree8, &high, 8}, {kEmbree16, &high, 16}};
  std::vector<EmbreeRawHit> embree_answers;
  kind_named(result.frames, kBvhQuery);
  kind_named(result.frames, kBvhPackets);
  for (const EmbreeKind& kind : embree_kinds) {
    embree_frame(*kind.embree, rays, kind.packet, embree_answers);
    TimedKind& timed = kind_named(result.frames, kind.name);
    timed.other_shape_pixels = embree_disagreements(*kind.embree, embree_answers, ours);
    if (!agrees_closely_enough(Agreement{timed.other_shape_pixels, std::nullopt}, false, result.hit_pixels))
      throw ValidationError(scene_path + ": " + kind.name + " disagrees with bvh on " +
                            std::to_string(timed.other_shape_pixels) + " pixels");
  }
  kind_named(result.frames, kBvhRenderer);
  kind_named(result.frames, kEmbreeRenderer);

  // Time: the passes take turns between the kinds, so that a slow spell hits all of them.
  RenderOptions one_thread;
  one_thread.threads = 1;
  Frame frame;
  for (int pass = 0; pass < passes; ++pass) {
    time_into(kind_named(result.frames, kBvhQuery), thread_cpu_ms, [&] { query_frame(*bvh.structure, rays, ours); });
    time_into(kind_named(result.frames, kBvhPackets), thread_cpu_ms,
              [&] { packet_query_frame(*bvh.structure, rays, packets); });
    for (const EmbreeKind& kind : embree_kinds)
      time_into(kind_named(result.frames, kind.name), thread_cpu_ms,
                [&] { embree_frame(*kind.embree, rays, kind.packet, embree_answers); });
    // The renderer works on a pool thread even when given one: the process's CPU time.
    time_into(kind_named(result.frames, kBvhRenderer), process_cpu_ms,
              [&] { render(scene, scene.camera, *bvh.structure, scene.width, scene.height, frame, one_thread); });
    time_into(kind_named(result.frames, kEmbreeRenderer), process_cpu_ms, [&] {
      render(scene, scene.camera, *embree_accel.structure, scene.width, scene.height, frame, one_thread);
    });
    // Builds: ours, its whole constructor; Embree's, rtcCommitScene (its device and buffers made before).
    // Each pass starts with another: the first build after the one-thread frames finds the other
    // cores idle for a while (on a virtual machine, their processors descheduled), and the builds
    // after it find them awake.
    const std::function<void()> builds[] = {
        [&] {
          const double build_cpu_start = process_cpu_ms();
          kind_named(result.builds, kBvhBuild)
              .wall_ms.push_back(build_accelerator(AccelKind::kBvh, scene.shapes).build_ms);
          kind_named(result.builds, kBvhBuild).cpu_ms.push_back(process_cpu_ms() - build_cpu_start);
        },
        [&] { embree_build(scene, kEmbreeMediumBuild, RTC_BUILD_QUALITY_MEDIUM, result); },
        [&] { embree_build(scene, kEmbreeHighBuild, RTC_BUILD_QUALITY_HIGH, result); }};
    const int build_count = int(std::size(builds));
    for (int b = 0; b < build_count; ++b) builds[(pass + b) % build_count]();
  }
  return result;
}

Json yardstick_ratios(const YardstickResult& r) {
  const double query = median_of(r.frames, kBvhQuery);
  const auto ratio = [](double a, double b) -> Json { return a > 0 && b > 0 ? Json(a / b) : Json(nullptr); };
  Json json;
  json["query_vs_embree_intersect1_high"] = ratio(query, median_of(r.frames, kEmbreeHigh));
  json["query_vs_embree_intersect1_medium"] = ratio(query, median_of(r.frames, kEmbreeMedium));
  json["query_vs_embree_intersect8"] = ratio(query, median_of(r.frames, kEmbree8));
  json["query_vs_embree_intersect16"] = ratio(query, median_of(r.frames, kEmbree16));
  json["packets_vs_embree_intersect8"] = ratio(median_of(r.frames, kBvhPackets), median_of(r.frames, kEmbree8));
  json["packets_vs_query"] = ratio(median_of(r.frames, kBvhPackets), query);
  json["renderer_vs_query"] = ratio(median_of(r.frames, kBvhRenderer), query);
  json["renderer_vs_packets"] = ratio(median_of(r.frames, kBvhRenderer), median_of(r.frames, kBvhPackets));
  json["build_vs_embree_medium"] = ratio(median_of(r.builds, kBvhBuild), median_of(r.builds, kEmbreeMediumBuild));
  return json;
}

std::string yardstick_table(const YardstickResult& r) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line,
                "yardstick on %s, %dx%d, %zu shapes (%d of the pixels hit; bvh checked against the linear list "
                "on %zu rays), medians of %zu passes, one thread:\n",
                r.scene.c_str(), r.width, r.height, r.shapes, r.hit_pixels, r.linear_rays,
                r.frames.empty() ? std::size_t(0) : r.frames.front().wall_ms.size());
  text += line;
  std::snprintf(line, sizeof line, "  %-34s %10s %10s %10s %14s %16s\n", "frame", "ms", "cpu ms", "Mrays/s",
                "vs rtcIntersect1", "other-shape px");
  text += line;
  const double reference = median_of(r.frames, kEmbreeHigh);
  const double rays = double(r.width) * double(r.height);
  for (const TimedKind& k : r.frames) {
    const double ms = median(k.wall_ms);
    std::snprintf(line, sizeof line, "  %-34s %10.2f %10.2f %10.2f %13.2fx %16d\n", k.name.c_str(), ms,
                  median(k.cpu_ms), ms > 0 ? rays / (ms * 1e3) : 0.0, reference > 0 ? ms / reference : 0.0,
                  k.other_shape_pixels);
    text += line;
  }
  std::snprintf(line, sizeof line, "  builds on every core, ms:");
  text += line;
  for (const TimedKind& k : r.builds) {
    std::snprintf(line, sizeof line, " %s %.1f", k.name.c_str(), median(k.wall_ms));
    text += line;
  }
  text += r.embree_native_ray16 ? "\n" : "\n  (this CPU's Embree traces 16-ray packets as two of 8)\n";
  return text;
}

namespace {

Json timed_json(const std::vector<TimedKind>& kinds) {
  Json json = Json::array();
  for (const TimedKind& k : kinds)
    json.push_back({{"name", k.name},
                    {"wall_ms", k.wall_ms},
                    {"cpu_ms", k.cpu_ms},
                    {"median_ms", median(k.wall_ms)},
                    {"median_cpu_ms", median(k.cpu_ms)},
                    {"other_shape_pixels", k.other_shape_pixels}});
  return json;
}

}  // namespace

Json yardstick_json(const YardstickResult& r) {
  Json json;
  json["scene"] = r.scene;
  json["width"] = r.width;
  json["height"] = r.height;
  json["shapes"] = r.shapes;
  json["hit_pixels"] = r.hit_pixels;
  json["linear_checked_rays"] = r.linear_rays;
  json["embree_native_ray16"] = r.embree_native_ray16;
  json["frames"] = timed_json(r.frames);
  json["builds"] = timed_json(r.builds);
  json["ratios"] = yardstick_ratios(r);
  return json;
}

Json yardstick_worst_json(const std::vector<YardstickResult>& results) {
  Json worst = Json::array();
  for (const YardstickResult& r : results) {
    const Json ratios = yardstick_ratios(r);
    for (const auto& item : ratios.items()) {
      const std::string name = item.key();
      const Json& value = item.value();
      if (value.is_null()) continue;
      auto found = std::find_if(worst.begin(), worst.end(), [&](const Json& w) { return w.at("ratio") == name; });
      if (found == worst.end())
        worst.push_back({{"ratio", name}, {"value", value}, {"scene", r.scene}});
      else if (value.get<double>() > found->at("value").get<double>())
        *found = {{"ratio", name}, {"value", value}, {"scene", r.scene}};
    }
  }
  return worst;
}

}  // namespace raycast
