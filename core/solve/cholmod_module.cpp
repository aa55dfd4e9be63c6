// The CHOLMOD module: the one shared object of the program that links CHOLMOD (and through it
// METIS, LAPACK and the BLAS). It only hands the core the functions it calls
// (cholmod_module.hpp); spd_solver.cpp loads it on first use.
//
// CHOLMOD's memory in huge pages. The main heap's reservation of huge pages (app/main.cpp,
// 1 GB) does not hold the factor of a large model, and glibc gives memory beyond it in 4 kB
// pages: the clamped plate at 19,881 particles faulted its 1.4 GB factor in 351,000 times, and
// the factorisation's BLAS ran 1.9 s (of 13 s) longer for the address translations of 4 kB
// pages. CHOLMOD takes its memory through SuiteSparse_config; the module points it at functions
// that give every block of at least kMappedBlock a mapping of its own, aligned to 2 MB and
// marked for transparent huge pages (honoured where the system's policy is "madvise" or
// "always"; a fresh anonymous mapping is zero, so calloc writes nothing), and every smaller
// block to malloc. The limit keeps CHOLMOD's workspaces, allocated and freed again and again, in
// the heap, whose pages stay mapped: at 8 MB the 5,041-particle plate faulted 2.5 times as often.
#include "core/solve/cholmod_module.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <mutex>
#include <sys/mman.h>
#include <unordered_map>

namespace {

constexpr std::size_t kMappedBlock = std::size_t(64) << 20;
constexpr std::size_t kHugePage = std::size_t(2) << 20;

struct Mapping {
  void* base;
  std::size_t length;  // of the mapping
  std::size_t size;    // asked for
};

// The mapped blocks, by the address handed out. Few (a factor, its workspace), and CHOLMOD
// allocates from the calling thread only; the lock keeps two solvers on two threads apart.
std::mutex& mapped_lock() {
  static std::mutex m;
  return m;
}
std::unordered_map<void*, Mapping>& mapped() {
  static std::unordered_map<void*, Mapping> blocks;
  return blocks;
}

void* map_block(std::size_t size) {
  const std::size_t length = size + kHugePage;  // room to align the start
  if (length < size) return nullptr;
  void* base = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) return nullptr;
  const auto b = reinterpret_cast<std::uintptr_t>(base);
  void* start = reinterpret_cast<void*>((b + kHugePage - 1) & ~(kHugePage - 1));
  madvise(start, size, MADV_HUGEPAGE);  // a hint: refused or ignored, the 4 kB pages serve
  try {
    const std::lock_guard<std::mutex> hold(mapped_lock());
    mapped().emplace(start, Mapping{base, length, size});
  } catch (...) {
    munmap(base, length);
    return nullptr;
  }
  return start;
}

// The mapping of p, removed from the table, or nullptr's base when p is not mapped here.
Mapping take_mapping(void* p) {
  const std::lock_guard<std::mutex> hold(mapped_lock());
  auto it = mapped().find(p);
  if (it == mapped().end()) return Mapping{nullptr, 0, 0};
  const Mapping m = it->second;
  mapped().erase(it);
  return m;
}

std::size_t mapped_size(void* p) {
  const std::lock_guard<std::mutex> hold(mapped_lock());
  auto it = mapped().find(p);
  return it == mapped().end() ? 0 : it->second.size;
}

void* block_malloc(std::size_t size) {
  return size >= kMappedBlock ? map_block(size) : std::malloc(size);
}

void* block_calloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > SIZE_MAX / size) return nullptr;
  const std::size_t bytes = count * size;
  return bytes >= kMappedBlock ? map_block(bytes) : std::calloc(count, size);
}

void block_free(void* p) {
  if (!p) return;
  const Mapping m = take_mapping(p);
  if (m.base)
    munmap(m.base, m.length);
  else
    std::free(p);
}

void* block_realloc(void* p, std::size_t size) {
  if (!p) return block_malloc(size);
  const std::size_t old = mapped_size(p);
  if (old == 0 && size < kMappedBlock) return std::realloc(p, size);
  // A mapped block, or a heap block growing past the limit: a new block and a copy.
  void* q = block_malloc(size);
  if (!q) return nullptr;  // p stays valid, as realloc's contract asks
  std::memcpy(q, p, std::min(size, old ? old : malloc_usable_size(p)));
  block_free(p);
  return q;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const shellsph::solve::CholmodApi*
shellsph_cholmod_module_api() {
  static const shellsph::solve::CholmodApi api = [] {
    SuiteSparse_config.malloc_func = &block_malloc;
    SuiteSparse_config.calloc_func = &block_calloc;
    SuiteSparse_config.realloc_func = &block_realloc;
    SuiteSparse_config.free_func = &block_free;
    return shellsph::solve::CholmodApi{shellsph::solve::kCholmodModuleVersion,
                                       &cholmod_start,
                                       &cholmod_finish,
                                       &cholmod_analyze,
                                       &cholmod_factorize,
                                       &cholmod_solve,
                                       &cholmod_free_factor,
                                       &cholmod_free_dense,
                                       kMappedBlock,
                                       &block_malloc,
                                       &block_calloc,
                                       &block_realloc,
                                       &block_free};
  }();
  return &api;
}
