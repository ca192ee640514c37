#include "app/check_run.h"

#include <cstdio>
#include <filesystem>

#include "app/check_report.h"
#include "app/progress_bar.h"
#include "core/atomic_file.h"
#include "core/output_folder.h"
#include "render/frame_files.h"
#include "render/renderer.h"

namespace raycast {
namespace fs = std::filesystem;
namespace {

bool is_there(const fs::path& path) {
  std::error_code error;
  return fs::exists(path, error);
}

template <typename Image>
void require_size(const Image& image, const std::string& shown, int width, int height, const std::string& size_origin) {
  if (image.width != width || image.height != height)
    throw FileError(shown + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " pixels, expected " + std::to_string(width) + "x" + std::to_string(height) + " (" + size_origin +
                    ")");
}

std::optional<FloatImage> read_float_image(const fs::path& path, int channels, const std::string& what, int width,
                                           int height, const std::string& size_origin) {
  if (!is_there(path)) return std::nullopt;
  FloatImage image = read_pfm(path.string());
  if (image.channels != channels)
    throw FileError(path.string() + ": a " + (image.channels == 1 ? "one-channel PFM (Pf)" : "three-channel PFM (PF)") +
                    ", expected " + what);
  require_size(image, path.string(), width, height, size_origin);
  return image;
}

std::optional<ByteImage> read_byte_image(const fs::path& path, int min_channels, const std::string& what, int width,
                                         int height, const std::string& size_origin) {
  if (!is_there(path)) return std::nullopt;
  ByteImage image = read_png(path.string());
  if (image.channels < min_channels)
    throw FileError(path.string() + ": " + std::to_string(image.channels) + " channel(s), expected " + what);
  require_size(image, path.string(), width, height, size_origin);
  return image;
}

// The files of the check: in --write OUT, beside this program's own render; else into the
// student's folder, replacing only check-* files raycast wrote there.
void write_check_files(const Scene& scene, const Options& options, const Frame& frame, const RenderRecord& record,
                       const CheckResult& result, const CheckTolerance& tolerance) {
  const std::string& dir = *options.check_dir;
  OutputFolder folder = options.write_dir ? OutputFolder(*options.write_dir) : OutputFolder(dir, SetScope{"check"});
  if (options.write_dir) add_frame_files(folder, frame, options.depth_range, record);
  if (!result.depth_image.empty())
    folder.write("check-depth.png", png_bytes(result.width, result.height, result.depth_image));
  if (!result.normal_image.empty())
    folder.write("check-normal.png", png_bytes(result.width, result.height, result.normal_image));
  folder.write("check.json", check_json(result, scene.path, dir, tolerance) + "\n");
  folder.commit();
}

}  // namespace

TheirImages read_their_images(const std::string& dir, int width, int height, const std::string& size_origin) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw FileError(dir + ": expected a folder of your images, found none");
  const fs::path folder(dir);
  TheirImages theirs;
  theirs.depth_t = read_float_image(folder / "depth.pfm", 1, "one channel (Pf) of t", width, height, size_origin);
  if (!theirs.depth_t)
    theirs.depth_grey = read_byte_image(folder / "depth.png", 1, "a grey or RGB image", width, height, size_origin);
  theirs.normal =
      read_float_image(folder / "normal.pfm", 3, "three channels (PF) of the normal", width, height, size_origin);
  if (!theirs.normal)
    theirs.normal_rgb = read_byte_image(folder / "normal.png", 3, "an RGB image", width, height, size_origin);
  if (!theirs.depth_t && !theirs.depth_grey && !theirs.normal && !theirs.normal_rgb)
    throw FileError(dir + ": holds none of depth.pfm, depth.png, normal.pfm, normal.png: expected at least one");
  return theirs;
}

int run_check(const Scene& scene, const Options& options) {
  const ImageSize size = image_size(options, scene);
  const std::string origin = options.width ? "--size" : "the scene's screen line";
  TheirImages theirs;
  try {
    theirs = read_their_images(*options.check_dir, size.width, size.height, origin);
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast --check: %s\n", error.what());
    return kCheckBadInput;
  }
  const BuiltAccelerator built = build_accelerator(options.accel, scene.shapes);
  Frame frame;
  RenderStats stats;
  {
    ProgressBar bar(!options.quiet);
    RenderOptions render_options;
    render_options.threads = options.threads;
    render_options.progress = [&](int done, int total) { bar.update(double(done) / total, "rendering"); };
    stats = render(scene, scene.camera, *built.structure, size.width, size.height, frame, render_options);
  }
  const CheckTolerance tolerance;
  const CheckResult result = check_frame(scene, frame, options.depth_range, theirs, tolerance);
  std::string compared;
  for (const std::string& name : result.compared) compared += (compared.empty() ? "" : ", ") + name;
  std::printf("%s against %s (%dx%d, %s):\n", options.check_dir->c_str(), scene.path.c_str(), size.width, size.height,
              compared.c_str());
  for (const std::string& line : check_report_lines(result)) std::printf("  %s\n", line.c_str());
  std::fflush(stdout);
  try {
    write_check_files(scene, options, frame, render_record(scene, scene.camera, options.accel, built.build_ms, stats),
                      result, tolerance);
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast --check: %s\n", error.what());
    return kCheckBadInput;
  }
  return result.agrees() ? 0 : kCheckDiffers;
}

}  // namespace raycast
