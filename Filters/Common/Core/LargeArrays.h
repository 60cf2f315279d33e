// Large arrays backed by transparent huge pages (2 MB) where the kernel offers them on request.
//
// A fresh page costs the kernel a fault on first touch. On this project's reference machine (a
// virtual machine, 2 cores) a 4 kB page's fault costs 8.5 us: 2.2 s per GB written for the first
// time, against 0.4 - 1.7 s per GB in 2 MB pages (Benchmarks/README.md, "Huge pages"). The
// bioimpedance solve on the paper body writes 1.3 - 2.1 GB of fresh memory per rank, and perf put
// 10 - 17% of its time in the kernel. Kernels whose /sys/kernel/mm/transparent_hugepage/enabled
// is madvise (this machine's) or always give huge pages to memory that asks for them: these
// helpers ask, for the arrays of AdviseHugePagesFrom bytes or more, before the first touch.
// Elsewhere (never, no MADV_HUGEPAGE) they are plain std::vector operations.
#ifndef pamtk_LargeArrays_h
#define pamtk_LargeArrays_h

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pamtk
{
/// Arrays of this size or more are advised (smaller ones hold at most one whole huge page).
constexpr std::size_t AdviseHugePagesFrom = std::size_t(4) << 20;

/// Asks the kernel to back the whole 2 MB pages inside [data, data + bytes) with huge pages
/// (no effect on pages already touched, nor where the kernel declines).
inline void AdviseHugePages(const void* data, std::size_t bytes) noexcept
{
#if defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// v = n copies of value (std::vector::assign), in fresh advised memory when v must grow to hold
/// a large array (memory v already holds has been touched: it is reused as assign would).
template <typename T>
void AssignLarge(std::vector<T>& v, std::size_t n, const T& value = T())
{
  if (n <= v.capacity() || n * sizeof(T) < AdviseHugePagesFrom)
  {
    v.assign(n, value);
    return;
  }
  std::vector<T> fresh;
  fresh.reserve(n);
  AdviseHugePages(fresh.data(), n * sizeof(T));
  fresh.assign(n, value);
  v.swap(fresh);
}

/// A vector of n copies of value, in advised memory when large.
template <typename T>
std::vector<T> LargeVector(std::size_t n, const T& value = T())
{
  std::vector<T> v;
  AssignLarge(v, n, value);
  return v;
}

/// A copy of `from`, in advised memory when large.
template <typename T>
std::vector<T> LargeCopy(const std::vector<T>& from)
{
  std::vector<T> v;
  if (from.size() * sizeof(T) >= AdviseHugePagesFrom)
  {
    v.reserve(from.size());
    AdviseHugePages(v.data(), from.size() * sizeof(T));
  }
  v.assign(from.begin(), from.end());
  return v;
}

/// Room for n elements (std::vector::reserve) in advised memory, for a vector filled by
/// push_back.
template <typename T>
void ReserveLarge(std::vector<T>& v, std::size_t n)
{
  if (n <= v.capacity())
    return;
  std::vector<T> fresh;
  fresh.reserve(n);
  if (n * sizeof(T) >= AdviseHugePagesFrom)
    AdviseHugePages(fresh.data(), n * sizeof(T));
  fresh.assign(v.begin(), v.end());
  v.swap(fresh);
}
}

#endif
