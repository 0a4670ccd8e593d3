// The executable's global operator new and delete put blocks of kLargeBlock bytes or more on
// mappings of their own marked for transparent huge pages (editor/huge_pages.cpp). Linked
// into the geotext executable and the benchmark programs, not into core: the library leaves
// its clients' allocator alone.
#pragma once

#include <cstddef>

namespace geotext {

inline constexpr std::size_t kLargeBlock = std::size_t{1} << 20;

struct LargeBlockCounts {
  long live = 0;        // large blocks handed out and not yet freed
  long handed_out = 0;  // large blocks handed out since the start
  long reused = 0;      // of those, how many were a freed block's mapping
  long cached = 0;      // freed mappings kept for reuse now
};

LargeBlockCounts large_block_counts();

}  // namespace geotext
