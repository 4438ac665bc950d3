// Shared by the command-line tool and the benchmarks (programs, not part of
// the library): keep freed memory for reuse instead of letting glibc trim the
// heap top and unmap large blocks, whose pages are then faulted in again on
// reuse. On the 2-core VMs this project is measured on a page fault costs
// ~11 us (first touch of 4 MB: 11 ms). A library must not change the
// process's allocator, so only the programs call this.
#ifndef CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_KEEP_FREED_MEMORY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_KEEP_FREED_MEMORY_H

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace ip_tools {

inline void keep_freed_memory() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024); // glibc's largest: bigger blocks are still mapped
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

} // namespace ip_tools

#endif // CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_KEEP_FREED_MEMORY_H
