// A writer's claim on the temporary files it makes in an output folder. The lease is the file
// DIR/.raycast-XXXXXXXX (a random number), held with flock for as long as the writer lives; its
// temporary files are DIR/.raycast-XXXXXXXX-NAME. A name with raycast's prefix and a random part
// is one raycast alone makes, and a lease that nobody holds is a writer that is gone: so a later
// writer removes exactly what killed writers left, and never a file of the user's or of a
// writer still at work (in this process or another, in any PID namespace).
#pragma once

#include <string>
#include <vector>

namespace raycast {

class WriterLease {
 public:
  // Takes a new lease in the folder open as dir_fd. Call with the folder's lock held, so that
  // remove_abandoned_temporaries never sees a lease made but not yet held. Throws FileError.
  WriterLease(int dir_fd, const std::string& shown_dir);
  // Removes the temporary files it handed out (unless kept) and the lease.
  ~WriterLease();
  WriterLease(const WriterLease&) = delete;
  WriterLease& operator=(const WriterLease&) = delete;

  // The temporary name of a file of the set; internal ones (the journal, the set record) take
  // a name starting with '.', which no file of a set has.
  std::string temporary_name(const std::string& name);

  // The journal names the temporary files now: whoever carries it out needs them, so they
  // outlive the lease (remove_abandoned_temporaries takes what the journal leaves).
  void keep_temporaries() { temporaries_.clear(); }

 private:
  int dir_fd_;
  int fd_ = -1;
  std::string lease_name_;                // .raycast-XXXXXXXX
  std::vector<std::string> temporaries_;  // handed out, to remove at the end
};

// Removes the temporary files and leases of writers that are gone. Call with the folder's lock
// held, after roll_forward (a journal's temporary files are its renames' sources).
void remove_abandoned_temporaries(int dir_fd);

}  // namespace raycast
