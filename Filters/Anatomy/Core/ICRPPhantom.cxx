#include "ICRPPhantom.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pamtk
{
namespace anatomy
{
extern const char* const ShippedOrganTissuesText; // ShippedOrganTissues.cxx, made by CMake

namespace
{
std::string Slurp(const std::string& path, bool& ok)
{
  std::ifstream in(path, std::ios::binary);
  ok = bool(in);
  if (!ok)
    return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The whitespace-separated integers of a text from `begin`, appended to `out`; returns false
/// (with the offending token) at the first token that is not an integer in 0..255.
bool ParseIds(
  const std::string& text, std::size_t begin, std::vector<std::uint8_t>& out, std::string& bad)
{
  const char* p = text.data() + begin;
  const char* end = text.data() + text.size();
  while (true)
  {
    while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t'))
      ++p;
    if (p == end)
      return true;
    const char* start = p;
    unsigned value = 0;
    while (p < end && *p >= '0' && *p <= '9' && value <= 255)
      value = 10 * value + unsigned(*p++ - '0');
    if (p == start || value > 255 ||
      (p < end && *p != ' ' && *p != '\n' && *p != '\r' && *p != '\t'))
    {
      const char* stop = start;
      while (stop < end && *stop != ' ' && *stop != '\n' && *stop != '\r' && *stop != '\t')
        ++stop;
      bad.assign(start, std::size_t(std::min<std::ptrdiff_t>(stop - start, 40)));
      return false;
    }
    out.push_back(std::uint8_t(value));
  }
}

std::string SlicePath(const std::string& directory, const std::string& prefix, int k)
{
  return directory + "/" + prefix + "_slice" + std::to_string(k) + ".g4dat";
}

std::string Thousands(std::size_t n)
{
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3)
    s.insert(std::size_t(i), ",");
  return s;
}
}

ICRPGeometry PublishedGeometry(const std::string& name)
{
  ICRPGeometry g;
  g.Name = name;
  if (name == "AM")
  {
    g.Dimensions = { 254, 127, 222 };
    g.Spacing = { 2.137, 2.137, 8.0 };
  }
  else if (name == "AF")
  {
    g.Dimensions = { 299, 137, 348 };
    g.Spacing = { 1.775, 1.775, 4.84 };
  }
  else
    throw std::invalid_argument(
      "unknown ICRP 110 phantom '" + name + "': AM (adult male) or AF (adult female)");
  for (std::size_t d = 0; d < 3; ++d) // voxel centres: the box's corner at the origin
    g.Origin[d] = 0.5 * g.Spacing[d];
  return g;
}

ICRPGeometry GeometryOfDimensions(const std::array<int, 3>& dimensions)
{
  for (const char* name : { "AM", "AF" })
  {
    const ICRPGeometry g = PublishedGeometry(name);
    if (g.Dimensions == dimensions)
      return g;
  }
  return {};
}

std::vector<ICRPOrgan> ReadOrganTable(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open the organ table " + path);
  std::vector<ICRPOrgan> organs;
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream s(line);
    ICRPOrgan organ;
    if (!(s >> organ.Id))
      continue; // the header lines and blank lines
    std::vector<std::string> words;
    std::string word;
    while (s >> word)
      words.push_back(word);
    if (words.size() < 3)
      throw std::runtime_error(path + " line " + std::to_string(number) +
        ": expected 'id name medium density', got '" + line + "'");
    try
    {
      std::size_t used = 0;
      organ.Density = std::stod(words.back(), &used);
      if (used != words.back().size())
        throw std::invalid_argument("density");
      organ.Medium = std::stoi(words[words.size() - 2], &used);
      if (used != words[words.size() - 2].size())
        throw std::invalid_argument("medium");
    }
    catch (const std::exception&)
    {
      throw std::runtime_error(path + " line " + std::to_string(number) +
        ": the last two columns (medium, density) are not numbers in '" + line + "'");
    }
    for (std::size_t w = 0; w + 2 < words.size(); ++w)
      organ.Name += (w ? " " : "") + words[w];
    if (organ.Id < 1 || organ.Id > 255)
      throw std::runtime_error(path + " line " + std::to_string(number) + ": organ id " +
        std::to_string(organ.Id) + " is outside 1..255");
    for (const ICRPOrgan& other : organs)
      if (other.Id == organ.Id)
        throw std::runtime_error(path + " line " + std::to_string(number) + ": organ id " +
          std::to_string(organ.Id) + " is listed twice");
    organs.push_back(organ);
  }
  if (organs.empty())
    throw std::runtime_error("the organ table " + path + " has no rows 'id name medium density'");
  return organs;
}

ICRPPhantom ReadSlices(const std::string& directory, const std::string& requested)
{
  const std::string prefix = requested.empty() ? PhantomOfSlices(directory) : requested;
  if (prefix.empty())
    throw std::runtime_error(
      "no AM_slice1.g4dat or AF_slice1.g4dat in " + directory + ": give the folder of the slices");
  ICRPPhantom phantom;
  std::array<int, 3> dims{ 0, 0, 0 };
  std::size_t perSlice = 0;
  for (int k = 1;; ++k)
  {
    const std::string path = SlicePath(directory, prefix, k);
    bool ok = false;
    const std::string text = Slurp(path, ok);
    if (!ok)
    {
      if (k == 1)
        throw std::runtime_error("cannot open " + path);
      throw std::runtime_error(path + " is missing: slice " + std::to_string(k) + " of " +
        std::to_string(dims[2]) + " (the header of slice 1 says " + std::to_string(dims[2]) +
        " slices)");
    }
    // The header: the whole array's dimensions.
    std::istringstream header(text);
    std::array<int, 3> d{ 0, 0, 0 };
    if (!(header >> d[0] >> d[1] >> d[2]))
      throw std::runtime_error(path + ": no header of three dimensions");
    if (k == 1)
    {
      dims = d;
      phantom.Geometry = GeometryOfDimensions(dims);
      if (phantom.Geometry.Name.empty())
        throw std::runtime_error(path + ": dimensions " + std::to_string(d[0]) + " x " +
          std::to_string(d[1]) + " x " + std::to_string(d[2]) +
          " are neither AM's (254 x 127 x 222) nor AF's (299 x 137 x 348)");
      if (phantom.Geometry.Name != prefix)
        throw std::runtime_error(path + ": the dimensions are " + phantom.Geometry.Name +
          "'s but the files are named " + prefix);
      perSlice = std::size_t(dims[0]) * std::size_t(dims[1]);
      phantom.Organs.reserve(phantom.Geometry.Count());
    }
    else if (d != dims)
      throw std::runtime_error(path + ": its header's dimensions differ from slice 1's");
    const std::size_t before = phantom.Organs.size();
    std::string bad;
    if (!ParseIds(text, std::size_t(header.tellg()), phantom.Organs, bad))
      throw std::runtime_error(path + ": '" + bad + "' is not an organ id (0..255)");
    const std::size_t got = phantom.Organs.size() - before;
    if (got != perSlice)
      throw std::runtime_error(path + " has " + Thousands(got) + " organ ids, expected " +
        Thousands(perSlice) + " (" + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
        ")");
    if (k == dims[2])
      break;
  }
  // A slice beyond the header's count is a sign of a mixed folder.
  if (std::ifstream(SlicePath(directory, prefix, dims[2] + 1)))
    throw std::runtime_error(SlicePath(directory, prefix, dims[2] + 1) +
      " exists, but the headers say " + std::to_string(dims[2]) + " slices");
  return phantom;
}

ICRPPhantom ReadArray(const std::string& path, const ICRPGeometry& geometry)
{
  bool ok = false;
  const std::string text = Slurp(path, ok);
  if (!ok)
    throw std::runtime_error("cannot open " + path);
  ICRPPhantom phantom;
  phantom.Geometry = geometry;
  phantom.Organs.reserve(geometry.Count());
  std::string bad;
  if (!ParseIds(text, 0, phantom.Organs, bad))
    throw std::runtime_error(path + ": '" + bad + "' after " + Thousands(phantom.Organs.size()) +
      " ids is not an organ id (0..255)");
  if (phantom.Organs.size() < geometry.Count())
    throw std::runtime_error(path + " is truncated: it holds " + Thousands(phantom.Organs.size()) +
      " organ ids of " + geometry.Name + "'s " + Thousands(geometry.Count()) + " (" +
      std::to_string(geometry.Dimensions[0]) + " x " + std::to_string(geometry.Dimensions[1]) +
      " x " + std::to_string(geometry.Dimensions[2]) + ")");
  if (phantom.Organs.size() > geometry.Count())
    throw std::runtime_error(path + " holds " + Thousands(phantom.Organs.size()) +
      " organ ids, more than " + geometry.Name + "'s " + Thousands(geometry.Count()) +
      ": is it the other phantom's file?");
  return phantom;
}

std::string PhantomOfSlices(const std::string& directory)
{
  for (const char* name : { "AM", "AF" })
    if (std::ifstream(SlicePath(directory, name, 1)))
      return name;
  return "";
}

std::string PhantomOfFileName(const std::string& path)
{
  const std::string base = std::filesystem::path(path).filename().string();
  for (const char* name : { "AM", "AF" })
    if (base.rfind(name, 0) == 0)
      return name;
  return "";
}

std::string FindOrganTable(const std::string& path, bool isDirectory, const std::string& name)
{
  namespace fs = std::filesystem;
  const fs::path folder = isDirectory ? fs::path(path) : fs::path(path).parent_path();
  const std::string file = name + "_organs.dat";
  for (const fs::path& candidate :
    { folder / file, folder / ".." / "P110_data_V1.2" / name / file })
  {
    std::error_code error;
    if (fs::is_regular_file(candidate, error))
      return candidate.lexically_normal().string();
  }
  return "";
}

void WriteArray(const ICRPPhantom& phantom, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot write " + path);
  for (std::size_t i = 0; i < phantom.Organs.size(); ++i)
    out << int(phantom.Organs[i])
        << ((i % 16 == 15 || i + 1 == phantom.Organs.size()) ? '\n' : ' ');
  if (!out)
    throw std::runtime_error("writing " + path + " failed");
}

namespace
{
OrganTissues ParseOrganTissues(std::istream& in, const std::string& name)
{
  OrganTissues table;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line))
  {
    ++number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty() || line[0] == '#')
      continue;
    std::vector<std::string> fields;
    std::istringstream s(line);
    std::string field;
    while (std::getline(s, field, '\t'))
      fields.push_back(field);
    if (!header)
    {
      if (fields.size() < 2 || fields[0] != "OrganId" || fields[1] != "Tissue")
        throw std::runtime_error(name + " line " + std::to_string(number) +
          ": the header must start with OrganId<TAB>Tissue");
      header = true;
      continue;
    }
    int id = -1;
    try
    {
      std::size_t used = 0;
      id = fields.empty() ? -1 : std::stoi(fields[0], &used);
      if (used != fields[0].size())
        id = -1;
    }
    catch (const std::exception&)
    {
      id = -1;
    }
    if (id < 0 || id > 255 || fields.size() < 2 || fields[1].empty())
      throw std::runtime_error(
        name + " line " + std::to_string(number) + ": expected 'organ id (0..255) <TAB> tissue'");
    if (!table.emplace(id, fields[1]).second)
      throw std::runtime_error(name + " line " + std::to_string(number) + ": organ id " +
        std::to_string(id) + " is mapped twice");
  }
  if (!header)
    throw std::runtime_error(name + ": no header OrganId<TAB>Tissue");
  return table;
}
}

OrganTissues ReadOrganTissues(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open the organ -> tissue table " + path);
  return ParseOrganTissues(in, path);
}

const OrganTissues& ShippedOrganTissues()
{
  static const OrganTissues table = []
  {
    std::istringstream in(ShippedOrganTissuesText);
    return ParseOrganTissues(in, "the shipped icrp110_organ_tissues.tsv");
  }();
  return table;
}

namespace
{
/// Organ ids of ICRP 110's arms and legs (the tables split skin, muscle, residual tissue,
/// vessels, cartilage and lymph nodes by region; the limb bones have their own ids).
bool IsArm(int id)
{
  return (id >= 13 && id <= 23) || id == 11 || id == 59 || id == 104 || id == 108 || id == 118 ||
    id == 124;
}

bool IsLeg(int id)
{
  return (id >= 28 && id <= 38) || id == 12 || id == 60 || id == 105 || id == 109 || id == 119 ||
    id == 125;
}
}

std::vector<ICRPLandmark> FindLandmarks(const ICRPPhantom& phantom)
{
  const ICRPGeometry& g = phantom.Geometry;
  const int nx = g.Dimensions[0], ny = g.Dimensions[1], nz = g.Dimensions[2];
  const auto at = [&](int i, int j, int k)
  { return int(phantom.Organs[(std::size_t(k) * ny + std::size_t(j)) * nx + std::size_t(i)]); };
  const auto position = [&](double i, double j, double k) -> std::array<double, 3> {
    return { (i + 0.5) * g.Spacing[0], (j + 0.5) * g.Spacing[1], (k + 0.5) * g.Spacing[2] };
  };
  // The body's mean column splits right (smaller x) from left.
  double sum = 0.0, count = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (at(i, j, k) != 0 && at(i, j, k) != 140)
          sum += i, count += 1.0;
  const double middle = count > 0.0 ? sum / count : 0.5 * nx;

  struct Voxel
  {
    int I, J, K;
  };
  std::vector<ICRPLandmark> landmarks;
  for (int side = 0; side < 2; ++side)
  {
    const std::string name = side == 0 ? "Right" : "Left";
    const auto onSide = [&](int i) { return side == 0 ? i < middle : i >= middle; };
    const auto collect = [&](std::initializer_list<int> ids)
    {
      std::vector<Voxel> voxels;
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            if (onSide(i) && std::find(ids.begin(), ids.end(), at(i, j, k)) != ids.end())
              voxels.push_back({ i, j, k });
      return voxels;
    };
    const auto centroid = [&](const std::vector<Voxel>& voxels, const std::string& what)
    {
      if (voxels.empty())
        throw std::runtime_error(
          "no " + what + " voxels on the " + name + " side: cannot place the landmarks there");
      double c[3] = { 0.0, 0.0, 0.0 };
      for (const Voxel& v : voxels)
        c[0] += v.I, c[1] += v.J, c[2] += v.K;
      const double n = double(voxels.size());
      return std::array<double, 3>{ c[0] / n, c[1] / n, c[2] / n };
    };
    const auto lowest = [&](std::vector<Voxel> voxels, double millimetres)
    {
      int bottom = nz;
      for (const Voxel& v : voxels)
        bottom = std::min(bottom, v.K);
      voxels.erase(std::remove_if(voxels.begin(), voxels.end(),
                     [&](const Voxel& v) { return (v.K - bottom) * g.Spacing[2] > millimetres; }),
        voxels.end());
      return voxels;
    };
    const auto highest = [&](std::vector<Voxel> voxels, double millimetres)
    {
      int top = -1;
      for (const Voxel& v : voxels)
        top = std::max(top, v.K);
      voxels.erase(std::remove_if(voxels.begin(), voxels.end(),
                     [&](const Voxel& v) { return (top - v.K) * g.Spacing[2] > millimetres; }),
        voxels.end());
      return voxels;
    };
    // The last voxel of the limb from `start` (voxel indices) stepping by (di, dj, dk).
    const auto surface =
      [&](const std::array<double, 3>& start, int di, int dj, int dk, bool (*limb)(int))
    {
      int i = int(std::lround(start[0])), j = int(std::lround(start[1])),
          k = int(std::lround(start[2]));
      int li = i, lj = j, lk = k;
      while (i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && limb(at(i, j, k)))
      {
        li = i, lj = j, lk = k;
        i += di, j += dj, k += dk;
      }
      return position(li, lj, lk);
    };
    const auto hand = centroid(collect({ 22, 23 }), "hand bone");
    const auto wrist = centroid(lowest(collect({ 19, 20, 21 }), 12.0), "ulna or radius");
    std::vector<Voxel> foot = collect({ 37, 38 });
    if (!foot.empty())
    {
      int front = ny, back = -1;
      for (const Voxel& v : foot)
        front = std::min(front, v.J), back = std::max(back, v.J);
      // The front third: the metatarsals, where a BIA current electrode goes (the front half
      // put AF's foot electrode 18 mm from the ankle's, so that 10 mm electrodes touched).
      const double third = front + (back - front) / 3.0;
      foot.erase(
        std::remove_if(foot.begin(), foot.end(), [&](const Voxel& v) { return v.J > third; }),
        foot.end());
    }
    const auto midfoot = centroid(foot, "foot bone");
    const auto ankle = centroid(lowest(collect({ 34, 35, 36 }), 12.0), "tibia or fibula");
    landmarks.push_back({ name + "Hand", position(hand[0], hand[1], hand[2]) });
    landmarks.push_back({ name + "Wrist", position(wrist[0], wrist[1], wrist[2]) });
    landmarks.push_back({ name + "Foot", position(midfoot[0], midfoot[1], midfoot[2]) });
    landmarks.push_back({ name + "Ankle", position(ankle[0], ankle[1], ankle[2]) });
    // The joints of the limb axes (vtkReferenceBodySource's names), for limb fibre directions.
    const auto shoulder = centroid(highest(collect({ 13, 14, 15 }), 16.0), "upper humerus");
    const auto hip = centroid(highest(collect({ 28, 29, 30 }), 16.0), "upper femur");
    const auto knee = centroid(lowest(collect({ 31, 32, 33 }), 16.0), "lower femur");
    landmarks.push_back({ name + "Shoulder", position(shoulder[0], shoulder[1], shoulder[2]) });
    landmarks.push_back({ "HipJoint" + name, position(hip[0], hip[1], hip[2]) });
    landmarks.push_back({ name + "Knee", position(knee[0], knee[1], knee[2]) });
    landmarks.push_back({ name + "HandDorsum", surface(hand, 0, 1, 0, IsArm) });
    landmarks.push_back({ name + "WristDorsum", surface(wrist, 0, 1, 0, IsArm) });
    landmarks.push_back({ name + "FootDorsum", surface(midfoot, 0, 0, 1, IsLeg) });
    landmarks.push_back({ name + "AnkleFront", surface(ankle, 0, -1, 0, IsLeg) });
  }
  return landmarks;
}

std::size_t ClearTissue(
  ICRPPhantom& phantom, const OrganTissues& tissues, const std::string& tissue)
{
  std::array<bool, 256> clear{};
  for (const auto& [id, name] : tissues)
    if (name == tissue && id > 0 && id < 256)
      clear[std::size_t(id)] = true;
  std::size_t cleared = 0;
  for (std::uint8_t& id : phantom.Organs)
    if (clear[id])
    {
      id = 0;
      ++cleared;
    }
  return cleared;
}

std::vector<int> UnmappedOrgans(const ICRPPhantom& phantom, const OrganTissues& tissues)
{
  std::array<bool, 256> seen{};
  for (std::uint8_t id : phantom.Organs)
    seen[id] = true;
  std::vector<int> missing;
  for (int id = 0; id < 256; ++id)
    if (seen[std::size_t(id)] && !tissues.count(id))
      missing.push_back(id);
  return missing;
}
std::vector<std::string> OrganNames(const std::vector<ICRPOrgan>& organs)
{
  std::vector<std::string> names(256);
  names[EndSlicesSkinId] = "Skin, first and last slices";
  for (const ICRPOrgan& organ : organs)
    names[std::size_t(organ.Id)] = organ.Name;
  return names;
}

void CheckOrganIds(
  const ICRPPhantom& phantom, const std::vector<ICRPOrgan>& organs, const OrganTissues& tissues)
{
  std::set<int> known{ 0, EndSlicesSkinId };
  for (const ICRPOrgan& organ : organs)
    known.insert(organ.Id);
  std::array<std::size_t, 256> count{};
  for (std::uint8_t id : phantom.Organs)
    ++count[id];
  for (int id = 0; id < 256; ++id)
    if (count[std::size_t(id)] && !known.count(id))
    {
      const auto at =
        std::size_t(std::find(phantom.Organs.begin(), phantom.Organs.end(), std::uint8_t(id)) -
          phantom.Organs.begin());
      const std::size_t nx = std::size_t(phantom.Geometry.Dimensions[0]),
                        ny = std::size_t(phantom.Geometry.Dimensions[1]);
      std::ostringstream m;
      m << "Organ id " << id << " (" << count[std::size_t(id)] << " voxels, the first at column "
        << at % nx << ", row " << (at / nx) % ny << ", slice " << at / (nx * ny)
        << ") is not in the organ table: is it the other phantom's?";
      throw std::invalid_argument(m.str());
    }
  const std::vector<int> unmapped = UnmappedOrgans(phantom, tissues);
  if (!unmapped.empty())
  {
    const std::vector<std::string> names = OrganNames(organs);
    std::ostringstream m;
    m << "The organ -> tissue table maps no tissue to organ id(s) ";
    for (std::size_t k = 0; k < unmapped.size(); ++k)
      m << (k ? ", " : "") << unmapped[k] << " (" << names[std::size_t(unmapped[k])] << ")";
    m << ": add them.";
    throw std::invalid_argument(m.str());
  }
}

std::vector<std::uint8_t> MergeTissues(
  const ICRPPhantom& phantom, const OrganTissues& tissues, std::vector<std::string>& byLabel)
{
  std::set<std::string> names;
  for (const auto& row : tissues)
    if (row.second != "Background")
      names.insert(row.second);
  byLabel.assign(1, "Background");
  byLabel.insert(byLabel.end(), names.begin(), names.end());
  if (byLabel.size() > 256)
    throw std::invalid_argument("The organ -> tissue table names " +
      std::to_string(byLabel.size() - 1) + " tissues; labels hold 255.");
  std::array<std::uint8_t, 256> labelOf{};
  for (const auto& row : tissues)
    labelOf[std::size_t(row.first)] =
      std::uint8_t(std::find(byLabel.begin(), byLabel.end(), row.second) - byLabel.begin());
  std::vector<std::uint8_t> labels(phantom.Organs.size());
  for (std::size_t v = 0; v < phantom.Organs.size(); ++v)
    labels[v] = labelOf[phantom.Organs[v]];
  return labels;
}
}
}
