// What memory the process may take, read from fixture trees laid out like /proc and
// /sys/fs/cgroup: the machine's MemAvailable, cgroup v2's and v1's limits minus usage, the
// tightest of a cgroup and its parents; the figures are worked out by hand.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/memory_available.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kMiB = 1024 * 1024;

// Writes text into root/relative, creating the folders on the way.
void put(const fs::path& root, const std::string& relative, const std::string& text) {
  fs::create_directories((root / relative).parent_path());
  std::ofstream(root / relative) << text;
}

// A machine with 8 GiB available, in the cgroups of cgroup_lines.
fs::path machine(const std::string& name, const std::string& cgroup_lines) {
  const fs::path root = fresh_temp_dir("raycast_memory_available", name);
  put(root, "proc/meminfo", "MemTotal:       16384000 kB\nMemFree:         1000000 kB\nMemAvailable:    8388608 kB\n");
  put(root, "proc/self/cgroup", cgroup_lines);
  fs::create_directories(root / "sys/fs/cgroup");
  return root;
}

}  // namespace

TEST_CASE("Memory available: MemAvailable's kibibytes, nothing from a file without it", "[memory]") {
  const fs::path root = machine("meminfo", "0::/\n");
  CHECK(meminfo_available_bytes(root / "proc/meminfo") == std::uint64_t(8388608) * 1024);
  put(root, "proc/meminfo", "MemTotal: 100 kB\n");
  CHECK_FALSE(meminfo_available_bytes(root / "proc/meminfo"));
  CHECK_FALSE(meminfo_available_bytes(root / "no_such_file"));
  fs::remove_all(root);
}

TEST_CASE("Memory available: without cgroup limits, the machine's MemAvailable", "[memory][cgroup]") {
  const fs::path root = machine("no_limits", "0::/user.slice/app.scope\n");
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.max", "max\n");
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.current", "1000\n");
  CHECK_FALSE(cgroup_available(root / "proc/self/cgroup", root / "sys/fs/cgroup"));
  const std::optional<MemoryAvailable> available = available_memory(root);
  REQUIRE(available);
  CHECK(available->bytes == 8 * 1024 * kMiB);
  CHECK(available->source == "the machine's MemAvailable");
  fs::remove_all(root);
}

TEST_CASE("Memory available: cgroup v2, a parent's limit applies to its child", "[memory][cgroup]") {
  // The scope has no limit of its own; its slice allows 1 GiB and uses 500 MiB of it.
  const fs::path root = machine("v2_parent", "0::/user.slice/app.scope\n");
  put(root, "sys/fs/cgroup/user.slice/memory.max", "1073741824\n");
  put(root, "sys/fs/cgroup/user.slice/memory.current", "524288000\n");
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.max", "max\n");
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.current", "1000\n");
  const std::optional<MemoryAvailable> available = available_memory(root);
  REQUIRE(available);
  CHECK(available->bytes == 1024 * kMiB - 500 * kMiB);
  CHECK(available->source == "cgroup v2 /user.slice's limit minus its usage");
  // A tighter limit of the scope's own wins: 300 MiB, of which 100 MiB are used.
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.max", std::to_string(300 * kMiB));
  put(root, "sys/fs/cgroup/user.slice/app.scope/memory.current", std::to_string(100 * kMiB));
  CHECK(available_memory(root)->bytes == 200 * kMiB);
  CHECK(available_memory(root)->source == "cgroup v2 /user.slice/app.scope's limit minus its usage");
  fs::remove_all(root);
}

TEST_CASE("Memory available: the inactive file cache counts as free, usage above the limit as none",
          "[memory][cgroup]") {
  const fs::path root = machine("v2_cache", "0::/box\n");
  put(root, "sys/fs/cgroup/box/memory.max", std::to_string(1000 * kMiB));
  put(root, "sys/fs/cgroup/box/memory.current", std::to_string(900 * kMiB));
  put(root, "sys/fs/cgroup/box/memory.stat",
      "anon 104857600\nfile 838860800\nactive_file 104857600\ninactive_file " + std::to_string(600 * kMiB) + "\n");
  CHECK(available_memory(root)->bytes == 1000 * kMiB - (900 - 600) * kMiB);
  put(root, "sys/fs/cgroup/box/memory.stat", "anon 1\n");
  put(root, "sys/fs/cgroup/box/memory.current", std::to_string(1200 * kMiB));  // over: the kernel is reclaiming
  CHECK(available_memory(root)->bytes == 0);
  fs::remove_all(root);
}

TEST_CASE("Memory available: cgroup v1's memory controller, its unlimited parents ignored", "[memory][cgroup]") {
  const fs::path root = machine("v1", "5:cpu,cpuacct:/docker/abc\n4:memory:/docker/abc\n0::/\n");
  put(root, "sys/fs/cgroup/memory/memory.limit_in_bytes", "9223372036854771712\n");  // v1's "no limit"
  put(root, "sys/fs/cgroup/memory/memory.usage_in_bytes", "5000000000\n");
  put(root, "sys/fs/cgroup/memory/docker/memory.limit_in_bytes", "9223372036854771712\n");
  put(root, "sys/fs/cgroup/memory/docker/memory.usage_in_bytes", "4000000000\n");
  put(root, "sys/fs/cgroup/memory/docker/abc/memory.limit_in_bytes", std::to_string(1024 * kMiB));
  put(root, "sys/fs/cgroup/memory/docker/abc/memory.usage_in_bytes", std::to_string(200 * kMiB));
  put(root, "sys/fs/cgroup/memory/docker/abc/memory.stat", "cache 0\ntotal_inactive_file " + std::to_string(24 * kMiB));
  const std::optional<MemoryAvailable> available = available_memory(root);
  REQUIRE(available);
  CHECK(available->bytes == (1024 - 200 + 24) * kMiB);
  CHECK(available->source == "cgroup v1 /docker/abc's limit minus its usage");
  fs::remove_all(root);
}

TEST_CASE("Memory available: a container's own cgroup namespace is read at the mount's root", "[memory][cgroup]") {
  // Inside a container /proc/self/cgroup says "0::/" and /sys/fs/cgroup is the container's cgroup.
  const fs::path root = machine("namespace", "0::/\n");
  put(root, "sys/fs/cgroup/memory.max", std::to_string(512 * kMiB));
  put(root, "sys/fs/cgroup/memory.current", std::to_string(12 * kMiB));
  CHECK(available_memory(root)->bytes == 500 * kMiB);
  // A path from outside the namespace that does not exist under the mount: its root still counts.
  put(root, "proc/self/cgroup", "0::/../../system.slice/docker-1.scope\n");
  CHECK(available_memory(root)->bytes == 500 * kMiB);
  put(root, "proc/self/cgroup", "0::/kubepods/pod1/c1\n");
  CHECK(available_memory(root)->bytes == 500 * kMiB);
  CHECK(available_memory(root)->source == "cgroup v2 /'s limit minus its usage");
  fs::remove_all(root);
}

TEST_CASE("Memory available: the hybrid layout's v2 tree in unified/", "[memory][cgroup]") {
  const fs::path root = machine("hybrid", "4:memory:/\n0::/user.slice\n");
  put(root, "sys/fs/cgroup/unified/user.slice/memory.max", std::to_string(64 * kMiB));
  put(root, "sys/fs/cgroup/unified/user.slice/memory.current", std::to_string(16 * kMiB));
  CHECK(available_memory(root)->bytes == 48 * kMiB);
  fs::remove_all(root);
}

TEST_CASE("Memory available: this machine's figure is read and plausible", "[memory]") {
  const std::optional<MemoryAvailable> available = available_memory();
  REQUIRE(available);  // Linux always has MemAvailable
  CHECK(available->bytes > 16 * kMiB);
  CHECK(available->bytes <= *meminfo_available_bytes("/proc/meminfo") + 256 * kMiB);  // never above the machine's
}
