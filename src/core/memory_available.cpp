#include "core/memory_available.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace raycast {
namespace {

namespace fs = std::filesystem;

// The file's first word as a number; nothing if it is missing or not a number ("max").
std::optional<std::uint64_t> number_in(const fs::path& file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word) || word.empty() || word.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  try {
    return std::stoull(word);
  } catch (const std::out_of_range&) {
    return std::nullopt;
  }
}

// The value of "key N" in a memory.stat file, 0 if absent.
std::uint64_t stat_value(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string name;
  std::uint64_t value = 0;
  while (in >> name >> value)
    if (name == key) return value;
  return 0;
}

// The process's cgroup path in the hierarchy whose controller list satisfies pick: "0::/a/b"
// for v2 (an empty list), "4:memory:/a/b" for v1's memory controller.
template <typename Pick>
std::optional<std::string> cgroup_path(const fs::path& proc_self_cgroup, Pick pick) {
  std::ifstream in(proc_self_cgroup);
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    if (pick(line.substr(first + 1, second - first - 1))) return line.substr(second + 1);
  }
  return std::nullopt;
}

bool lists_memory(const std::string& controllers) {
  std::istringstream names(controllers);
  for (std::string name; std::getline(names, name, ',');)
    if (name == "memory") return true;
  return false;
}

struct CgroupFiles {
  const char* limit;          // the limit ("max" or absent: none)
  const char* usage;          // what the cgroup uses now
  const char* inactive_file;  // memory.stat's key for reclaimable page cache
};
constexpr CgroupFiles kV2Files{"memory.max", "memory.current", "inactive_file"};
constexpr CgroupFiles kV1Files{"memory.limit_in_bytes", "memory.usage_in_bytes", "total_inactive_file"};

// v1 writes "no limit" as the largest multiple of the page size below 2^63.
constexpr std::uint64_t kNoLimit = std::uint64_t(1) << 62;

// The smallest headroom of mount/path and its parents up to mount. A path that does not exist
// under mount (a container's own cgroup namespace, whose root is its cgroup) is read at mount.
void tighten_from(const fs::path& mount, const std::string& path, const CgroupFiles& files, const std::string& kind,
                  std::optional<MemoryAvailable>& best) {
  fs::path relative = fs::path(path).relative_path().lexically_normal();
  if (!relative.empty() && relative.filename().empty()) relative = relative.parent_path();  // "a/b/"
  std::error_code error;
  if (relative.native().rfind("..", 0) == 0 || !fs::is_directory(mount / relative, error)) relative.clear();
  for (;;) {
    const fs::path dir = mount / relative;
    const std::optional<std::uint64_t> limit = number_in(dir / files.limit);
    const std::optional<std::uint64_t> usage = number_in(dir / files.usage);
    if (limit && usage && *limit < kNoLimit) {
      const std::uint64_t reclaimable = stat_value(dir / "memory.stat", files.inactive_file);
      const std::uint64_t used = *usage > reclaimable ? *usage - reclaimable : 0;
      const std::uint64_t left = *limit > used ? *limit - used : 0;
      if (!best || left < best->bytes)
        best = MemoryAvailable{left, "cgroup " + kind + " /" + relative.string() + "'s limit minus its usage"};
    }
    if (relative.empty()) break;
    relative = relative.parent_path();
  }
}

}  // namespace

std::optional<std::uint64_t> meminfo_available_bytes(const fs::path& meminfo) {
  std::ifstream in(meminfo);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    std::uint64_t kibibytes = 0;
    if (words >> key >> kibibytes && key == "MemAvailable:") return kibibytes * 1024;
  }
  return std::nullopt;
}

std::optional<MemoryAvailable> cgroup_available(const fs::path& proc_self_cgroup, const fs::path& cgroup_root) {
  std::optional<MemoryAvailable> best;
  if (const std::optional<std::string> v2 =
          cgroup_path(proc_self_cgroup, [](const std::string& controllers) { return controllers.empty(); })) {
    // Unified (v2 only) at the root; in the hybrid layout of older systemd, beside v1 in unified/.
    tighten_from(cgroup_root, *v2, kV2Files, "v2", best);
    if (fs::is_directory(cgroup_root / "unified")) tighten_from(cgroup_root / "unified", *v2, kV2Files, "v2", best);
  }
  if (const std::optional<std::string> v1 = cgroup_path(proc_self_cgroup, lists_memory))
    tighten_from(cgroup_root / "memory", *v1, kV1Files, "v1", best);
  return best;
}

std::optional<MemoryAvailable> available_memory(const fs::path& root) {
  std::optional<MemoryAvailable> best;
  if (const std::optional<std::uint64_t> machine = meminfo_available_bytes(root / "proc/meminfo"))
    best = MemoryAvailable{*machine, "the machine's MemAvailable"};
  const std::optional<MemoryAvailable> cgroup = cgroup_available(root / "proc/self/cgroup", root / "sys/fs/cgroup");
  if (cgroup && (!best || cgroup->bytes < best->bytes)) best = cgroup;
  return best;
}

}  // namespace raycast
