// How much memory this process may still take: the smallest of what the machine has free and
// what its control groups (cgroups: a container's, a systemd unit's) leave it. A guard that
// read only the machine's figure let a 1 GB container start a 6000 x 6000 render, which the
// kernel then killed without a word (exit 137).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace raycast {

struct MemoryAvailable {
  std::uint64_t bytes = 0;  // what an allocation may still take
  std::string source;       // where the figure comes from, for messages: "the machine's MemAvailable", ...
};

// The kernel's estimate of the memory available to a new allocation (MemAvailable in the
// meminfo file, /proc/meminfo), or nothing where it cannot be read.
std::optional<std::uint64_t> meminfo_available_bytes(const std::filesystem::path& meminfo);

// What the process's cgroups leave: for each cgroup from the process's own up to the root
// (a parent's limit applies to its children too), its limit minus its usage, the smallest of
// them; nothing when none has a limit. proc_self_cgroup lists the process's cgroups
// (/proc/self/cgroup); cgroup_root is where the hierarchies are mounted (/sys/fs/cgroup).
// Reads cgroup v2 (memory.max, memory.current) and v1 (memory/ memory.limit_in_bytes,
// memory.usage_in_bytes); usage counts without the inactive file cache (memory.stat), which the
// kernel gives back before it kills anything.
std::optional<MemoryAvailable> cgroup_available(const std::filesystem::path& proc_self_cgroup,
                                                const std::filesystem::path& cgroup_root);

// The smaller of the two, read under root ("/" but in tests: root/proc/meminfo,
// root/proc/self/cgroup, root/sys/fs/cgroup); nothing where neither can be read.
std::optional<MemoryAvailable> available_memory(const std::filesystem::path& root = "/");

}  // namespace raycast
