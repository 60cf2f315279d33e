// The first touch of fresh memory in 4 kB pages (a plain std::vector) and in 2 MB pages
// (pamtk::LargeVector, Common/Core/LargeArrays.h), then reads of the touched memory: why the
// bioimpedance solver's large arrays ask for huge pages. A harness that prints figures.
//   pamtkBenchmarkLargeArrays [GB] [ROUNDS]
#include "LargeArrays.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Setting(const char* path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}
}

int main(int argc, char* argv[])
{
  const double gigabytes = argc > 1 ? std::atof(argv[1]) : 1.0;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  const auto n = std::size_t(gigabytes * (1 << 30) / sizeof(double));
  std::printf("transparent huge pages: %s (defrag: %s)\n",
    Setting("/sys/kernel/mm/transparent_hugepage/enabled").c_str(),
    Setting("/sys/kernel/mm/transparent_hugepage/defrag").c_str());
  for (int round = 0; round < rounds; ++round)
    for (bool advised : { false, true })
    {
      auto start = std::chrono::steady_clock::now();
      std::vector<double> v =
        advised ? pamtk::LargeVector<double>(n, 1.0) : std::vector<double>(n, 1.0);
      const double touch = Seconds(start);
      start = std::chrono::steady_clock::now();
      const double sum = std::accumulate(v.begin(), v.end(), 0.0);
      const double read = Seconds(start);
      std::printf("round %d, %-16s: first touch of %.2f GB %.3f s (%.2f s per GB), one read "
                  "%.3f s (sum %.0f)\n",
        round, advised ? "2 MB pages asked" : "4 kB pages", gigabytes, touch, touch / gigabytes,
        read, sum);
    }
  return 0;
}
