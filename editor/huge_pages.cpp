// Large blocks on transparent huge pages (docs/ARCHITECTURE.md, "Memory").
//
// Opening a model allocates a few hundred MiB in arrays of one to a hundred MiB (the soup,
// OpenMesh's kernel arrays, the geometry cache, the output copy). With 4 KiB pages a fresh
// process spends most of its load in first-touch page faults (about 30,000 for the 346k-face
// armadillo, each costing microseconds under a hypervisor). Linux backs a region marked
// MADV_HUGEPAGE with 2 MiB pages where a whole aligned 2 MiB extent lies inside it, but
// glibc's malloc gives large blocks mappings of their own size at 4 KiB alignment (and its
// `glibc.malloc.hugetlb` tunable can only be set before the process starts), so this
// replaces the global operator new and delete of the executable: a block of kLargeBlock
// bytes or more gets its own 2 MiB-aligned mapping, a multiple of 2 MiB long and marked for
// huge pages; smaller blocks stay with malloc. Where transparent huge pages are off the
// advice is ignored and the mapping behaves as glibc's own would.
//
// A freed mapping is kept for reuse (up to kCachedBytes in all, the oldest unmapped first):
// first-touch faults cost far more than the writes, and loading frees the polygon soup just
// before the caches of about its size are built; each build of the editor's output copy
// reuses the last one's.
//
// Large blocks are 2 MiB-aligned and listed with their length; operator delete looks a
// pointer up only when it is 2 MiB-aligned (malloc's pointers rarely are, and one that is
// and is not listed goes to free), so small blocks pay one bit test.
#include "editor/huge_pages.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <unordered_map>
#include <vector>

namespace geotext {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kCachedBytes = std::size_t{256} << 20;

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

// The registry's own containers allocate through malloc, so that they never re-enter
// operator new.
template <class T>
struct MallocAllocator {
  using value_type = T;
  MallocAllocator() = default;
  template <class U>
  MallocAllocator(const MallocAllocator<U>&) {}
  T* allocate(std::size_t n) {
    if (void* p = std::malloc(n * sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  bool operator==(const MallocAllocator<U>&) const { return true; }
};

struct Mapping {
  std::uintptr_t address = 0;
  std::size_t length = 0;
};

struct Registry {
  std::mutex mutex;
  // Blocks handed out: address -> mapping length.
  std::unordered_map<std::uintptr_t, std::size_t, std::hash<std::uintptr_t>,
                     std::equal_to<std::uintptr_t>,
                     MallocAllocator<std::pair<const std::uintptr_t, std::size_t>>>
      live;
  std::vector<Mapping, MallocAllocator<Mapping>> cached;  // freed, oldest first
  std::size_t cached_bytes = 0;
  LargeBlockCounts counts;
};

// Never destroyed: blocks may be freed by other statics' destructors after main returns.
Registry& registry() {
  static Registry* r = new (std::malloc(sizeof(Registry))) Registry;
  return *r;
}

// A new mapping of `length` bytes (a multiple of 2 MiB) at a 2 MiB boundary, or 0.
std::uintptr_t map_aligned(std::size_t length) {
  void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return 0;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = round_up(start, kHugePage);
  const std::uintptr_t end = start + length + kHugePage;
  if (aligned > start) munmap(raw, aligned - start);
  if (end > aligned + length) munmap(reinterpret_cast<void*>(aligned + length), end - aligned - length);
  madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // EINVAL without THP
  return aligned;
}

// A cached mapping of at least n bytes and at most twice that, the shortest (the last freed
// of those, its pages the likeliest still in cache); 0 if none. Called with the registry
// locked.
Mapping take_cached(Registry& r, std::size_t n) {
  std::size_t best = r.cached.size();
  for (std::size_t i = 0; i < r.cached.size(); ++i) {
    const std::size_t length = r.cached[i].length;
    if (length >= n && length <= 2 * round_up(n, kHugePage) &&
        (best == r.cached.size() || length <= r.cached[best].length))
      best = i;
  }
  if (best == r.cached.size()) return {};
  const Mapping m = r.cached[best];
  r.cached.erase(r.cached.begin() + static_cast<std::ptrdiff_t>(best));
  r.cached_bytes -= m.length;
  ++r.counts.reused;
  return m;
}

void* allocate_large(std::size_t n) {
  Registry& r = registry();
  Mapping m;
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    m = take_cached(r, n);
  }
  if (m.address == 0) {
    m.length = round_up(n, kHugePage);
    m.address = map_aligned(m.length);
    if (m.address == 0) return nullptr;
  }
  try {
    std::lock_guard<std::mutex> lock(r.mutex);
    r.live.emplace(m.address, m.length);
    ++r.counts.live;
    ++r.counts.handed_out;
  } catch (...) {  // the registry could not grow: the block is not handed out
    munmap(reinterpret_cast<void*>(m.address), m.length);
    return nullptr;
  }
  return reinterpret_cast<void*>(m.address);
}

// Takes p back when it is a large block (cached, or unmapped when the cache is full);
// false when it is not one. Unmapping under the lock keeps the cache and the mappings in
// step whatever fails; it is rare (a block past the cache's size, or the oldest ones).
bool release_large(void* p) {
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  if (address == 0 || address % kHugePage != 0) return false;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.live.find(address);
  if (it == r.live.end()) return false;
  const Mapping m{address, it->second};
  r.live.erase(it);
  --r.counts.live;
  if (m.length > kCachedBytes) {
    munmap(p, m.length);
    return true;
  }
  try {
    r.cached.push_back(m);
  } catch (...) {  // no room to remember it: give it back now
    munmap(p, m.length);
    return true;
  }
  r.cached_bytes += m.length;
  std::size_t oldest = 0;
  for (; r.cached_bytes > kCachedBytes; ++oldest) {
    munmap(reinterpret_cast<void*>(r.cached[oldest].address), r.cached[oldest].length);
    r.cached_bytes -= r.cached[oldest].length;
  }
  r.cached.erase(r.cached.begin(), r.cached.begin() + static_cast<std::ptrdiff_t>(oldest));
  return true;
}

// A large block that cannot be mapped is not tried with malloc, which would map it the same
// way (or, under a sanitizer, abort on an impossible size instead of failing).
void* try_allocate(std::size_t n) {
  if (n >= kLargeBlock) return allocate_large(n);
  return std::malloc(n == 0 ? 1 : n);
}

// The standard's loop: call the new-handler until the allocation succeeds or there is none.
void* allocate(std::size_t n) {
  for (;;) {
    if (void* p = try_allocate(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* allocate_nothrow(std::size_t n) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}

void release(void* p) noexcept {
  if (!release_large(p)) std::free(p);
}

// Blocks below kLargeBlock stay with malloc; glibc would give those above 128 KiB mappings
// of their own (or trim them off the heap's top) when freed and fault them in again at the
// next allocation, so every rebuild of a mid-sized mesh's arrays paid first-touch faults.
// A fixed mmap threshold at glibc's own dynamic maximum (32 MiB) and a trim threshold above
// it keep them on the heap for reuse.
const bool kMallocTuned = [] {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  return true;
}();

}  // namespace

LargeBlockCounts large_block_counts() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  LargeBlockCounts c = r.counts;
  c.cached = static_cast<long>(r.cached.size());
  return c;
}

}  // namespace geotext

void* operator new(std::size_t n) { return geotext::allocate(n); }
void* operator new[](std::size_t n) { return geotext::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return geotext::allocate_nothrow(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return geotext::allocate_nothrow(n);
}
void operator delete(void* p) noexcept { geotext::release(p); }
void operator delete[](void* p) noexcept { geotext::release(p); }
void operator delete(void* p, std::size_t) noexcept { geotext::release(p); }
void operator delete[](void* p, std::size_t) noexcept { geotext::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { geotext::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { geotext::release(p); }
