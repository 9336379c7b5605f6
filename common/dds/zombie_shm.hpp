// File: zombie_shm.hpp
// The shared-memory files a killed Fast DDS process leaves in /dev/shm, and
// their removal. Fast DDS 2.9.1 names them
//   fastrtps_<16 chars>         a participant's data segment
//   fastrtps_port<N>            a listening port (ring of buffer descriptors)
//   <either>_el                 the lock its live owner holds (flock)
//   sem.fastrtps_port<N>_mutex  the port's creation mutex
// `fastdds shm clean` from 2.9.1 matches ports of at most five digits and
// so never sees the ports lamas draws above 65535 (fresh_identity.hpp);
// every SIGKILLed lamas process leaked about 0.6 MB until this.
//
//   const int removed = RemoveZombieShmFiles("/dev/shm");
#pragma once

#include <chrono>
#include <string>

namespace lamas::dds {

// Removes, in `dir`:
//  * a segment or port whose _el lock no process holds, with its files;
//  * a port file without a lock file that no process has mapped (a port a
//    writer re-created after its owner died), with its mutex;
//  * a port mutex older than `min_age` whose port is gone.
// Files of live participants are never touched. Best effort: a file that
// cannot be removed is left. Returns the number of files removed.
int RemoveZombieShmFiles(const std::string& dir, std::chrono::seconds min_age = std::chrono::seconds(60));

}  // namespace lamas::dds
