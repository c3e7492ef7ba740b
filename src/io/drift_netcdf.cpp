// SPDX-License-Identifier: Apache-2.0
// Drift from NetCDF through libnetcdf's C API: east/north components on a lat/lon or x/y grid.
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "drift_sources.hpp"
#include "ghpf/limits.hpp"
#include "io_error.hpp"
#include "netcdf_classic.hpp"

namespace ghpf::io::detail {
namespace {

namespace fs = std::filesystem;

// Tried in order when no names are given: the usual wind and current names.
const std::vector<std::pair<std::string, std::string>> kComponentNames = {
    {"U", "V"},      {"u", "v"},   {"uwnd", "vwnd"},
    {"u10", "v10"},  {"uo", "vo"}, {"water_u", "water_v"},
    {"UGRD", "VGRD"}};

class NcFile {
 public:
  explicit NcFile(const fs::path& path) : path_(path) {
    detail::require_regular_file(path);
    check_netcdf_classic_header(path);
    check(nc_open(path.c_str(), NC_NOWRITE, &id_), "cannot open as NetCDF", ErrorCode::kFormat);
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  void check(int status, const std::string& what, ErrorCode code = ErrorCode::kFormat) const {
    if (status != NC_NOERR) fail(code, path_, what + ": " + nc_strerror(status));
  }
  int id() const { return id_; }
  const fs::path& path() const { return path_; }

  std::optional<int> variable(const std::string& name) const {
    int v = 0;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
  }
  std::string name(int var) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_varname(id_, var, buf), "cannot read a variable name");
    return buf;
  }
  std::optional<std::string> text_attribute(int var, const char* att) const {
    nc_type type = 0;
    std::size_t len = 0;
    if (nc_inq_att(id_, var, att, &type, &len) != NC_NOERR || type != NC_CHAR) return std::nullopt;
    std::string s(len, '\0');
    check(nc_get_att_text(id_, var, att, s.data()), std::string("cannot read attribute ") + att);
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  std::optional<double> number_attribute(int var, const char* att) const {
    nc_type type = 0;
    std::size_t len = 0;
    if (nc_inq_att(id_, var, att, &type, &len) != NC_NOERR || type == NC_CHAR || len != 1) {
      return std::nullopt;
    }
    double v = 0.0;
    check(nc_get_att_double(id_, var, att, &v), std::string("cannot read attribute ") + att);
    return v;
  }
  std::vector<int> dimensions(int var) const {
    int n = 0;
    check(nc_inq_varndims(id_, var, &n), "cannot read dimensions");
    std::vector<int> dims(static_cast<std::size_t>(n));
    if (n > 0) check(nc_inq_vardimid(id_, var, dims.data()), "cannot read dimensions");
    return dims;
  }
  std::size_t length(int dim) const {
    std::size_t len = 0;
    check(nc_inq_dimlen(id_, dim, &len), "cannot read a dimension length");
    return len;
  }
  std::string dimension_name(int dim) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_dimname(id_, dim, buf), "cannot read a dimension name");
    return buf;
  }

 private:
  fs::path path_;
  int id_ = -1;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::pair<int, int> find_components(const NcFile& f, const DriftLoadOptions& o) {
  if (!o.u_variable.empty() || !o.v_variable.empty()) {
    const auto u = f.variable(o.u_variable);
    const auto v = f.variable(o.v_variable);
    if (!u || !v) {
      fail(ErrorCode::kFormat, f.path(),
           "no variable '" + (!u ? o.u_variable : o.v_variable) + "' (from --drift-vars)");
    }
    return {*u, *v};
  }
  for (const auto& [un, vn] : kComponentNames) {
    const auto u = f.variable(un);
    const auto v = f.variable(vn);
    if (u && v) return {*u, *v};
  }
  int count = 0;
  nc_inq_nvars(f.id(), &count);
  std::optional<int> u, v;
  for (int k = 0; k < count; ++k) {
    const std::string sn = lower(f.text_attribute(k, "standard_name").value_or(""));
    if (sn.rfind("eastward_", 0) == 0 && !u) u = k;
    if (sn.rfind("northward_", 0) == 0 && !v) v = k;
  }
  if (u && v) return {*u, *v};
  fail(ErrorCode::kFormat, f.path(),
       "no east/north drift variables found (tried U/V, u/v, uwnd/vwnd, u10/v10, uo/vo, "
       "water_u/water_v, UGRD/VGRD and eastward_*/northward_* standard names); name them with "
       "--drift-vars U,V");
}

struct Axis {
  std::vector<double> values;
  bool degrees = false;
  double metres_per_unit = 1.0;
};

// The coordinate variable of a dimension (same name, one-dimensional) and what its units mean.
Axis read_axis(const NcFile& f, int dim, bool is_x) {
  const std::string name = f.dimension_name(dim);
  const auto var = f.variable(name);
  if (!var || f.dimensions(*var).size() != 1) {
    fail(ErrorCode::kFormat, f.path(), "dimension '" + name + "' has no coordinate variable");
  }
  Axis a;
  a.values.resize(f.length(dim));
  f.check(nc_get_var_double(f.id(), *var, a.values.data()), "cannot read '" + name + "'");
  const std::string units = lower(f.text_attribute(*var, "units").value_or(""));
  const std::string lname = lower(name);
  if (units.rfind("degree", 0) == 0 || lname.rfind("lon", 0) == 0 || lname.rfind("lat", 0) == 0) {
    a.degrees = true;
  } else if (units == "m" || units == "metre" || units == "meter" || units == "metres" ||
             units == "meters") {
    a.metres_per_unit = 1.0;
  } else if (units == "km" || units == "kilometre" || units == "kilometer") {
    a.metres_per_unit = 1000.0;
  } else {
    fail(ErrorCode::kFormat, f.path(),
         "coordinate '" + name + "' has units '" + units +
             "'; expected degrees_east/degrees_north, m or km");
  }
  (void)is_x;
  return a;
}

// Speed units to m/s.
double speed_scale(const NcFile& f, int var) {
  const auto units = f.text_attribute(var, "units");
  if (!units) return 1.0;
  const std::string u = lower(*units);
  if (u == "m/s" || u == "m s-1" || u == "m s**-1" || u == "m.s-1" || u == "meters/second" ||
      u == "metres/second" || u == "meter second-1" || u == "m/sec") {
    return 1.0;
  }
  if (u == "cm/s" || u == "cm s-1") return 0.01;
  if (u == "knots" || u == "knot" || u == "kt") return 1852.0 / 3600.0;
  fail(ErrorCode::kFormat, f.path(),
       "variable '" + f.name(var) + "' has units '" + *units + "'; expected m/s, cm/s or knots");
}

// The value that marks a missing one: the variable's _FillValue, else its type's default fill,
// which libnetcdf returns for data never written (9.96921e36 for a float); none for a variable
// stored without fill or of no numeric type.
std::optional<double> fill_value(const NcFile& f, int var) {
  if (const auto given = f.number_attribute(var, "_FillValue")) return given;
  int no_fill = 0;
  f.check(nc_inq_var_fill(f.id(), var, &no_fill, nullptr), "cannot read the fill mode");
  if (no_fill != 0) return std::nullopt;
  nc_type type = 0;
  f.check(nc_inq_vartype(f.id(), var, &type), "cannot read a variable's type");
  // By nc_type, NC_BYTE (1) to NC_UINT64 (11); a char variable is refused when it is read.
  constexpr double kDefaults[12] = {0.0,
                                    NC_FILL_BYTE,
                                    0.0,
                                    NC_FILL_SHORT,
                                    NC_FILL_INT,
                                    NC_FILL_FLOAT,
                                    NC_FILL_DOUBLE,
                                    NC_FILL_UBYTE,
                                    NC_FILL_USHORT,
                                    NC_FILL_UINT,
                                    static_cast<double>(NC_FILL_INT64),
                                    static_cast<double>(NC_FILL_UINT64)};
  if (type < NC_BYTE || type > NC_UINT64 || type == NC_CHAR) return std::nullopt;
  return kDefaults[type];
}

std::vector<double> read_component(const NcFile& f, int var, const std::vector<int>& dims,
                                   const DriftLoadOptions& o) {
  const std::size_t rank = dims.size();
  std::vector<std::size_t> start(rank, 0), count(rank, 1);
  for (std::size_t k = 0; k + 2 < rank; ++k) {
    const std::size_t len = f.length(dims[k]);
    if (k == 0) {
      if (o.time_index >= len) {
        fail(ErrorCode::kFormat, f.path(),
             "--drift-time " + std::to_string(o.time_index) + " is outside dimension '" +
                 f.dimension_name(dims[k]) + "' of length " + std::to_string(len));
      }
      start[k] = o.time_index;
    } else if (len != 1) {
      fail(ErrorCode::kFormat, f.path(),
           "variable '" + f.name(var) + "' has a second leading dimension '" +
               f.dimension_name(dims[k]) + "' of length " + std::to_string(len) +
               "; only one (time) can be chosen");
    }
  }
  count[rank - 2] = f.length(dims[rank - 2]);
  count[rank - 1] = f.length(dims[rank - 1]);
  std::vector<double> data(count[rank - 2] * count[rank - 1]);
  f.check(nc_get_vara_double(f.id(), var, start.data(), count.data(), data.data()),
          "cannot read '" + f.name(var) + "'", ErrorCode::kIo);
  const auto fill = fill_value(f, var);
  const auto missing = f.number_attribute(var, "missing_value");
  const double scale = f.number_attribute(var, "scale_factor").value_or(1.0);
  const double offset = f.number_attribute(var, "add_offset").value_or(0.0);
  const double to_mps = speed_scale(f, var);
  for (std::size_t k = 0; k < data.size(); ++k) {
    if ((fill && data[k] == *fill) || (missing && data[k] == *missing)) {
      fail(ErrorCode::kInvalidMap, f.path(),
           "variable '" + f.name(var) + "' has a missing value at row " +
               std::to_string(k / count[rank - 1]) + ", column " +
               std::to_string(k % count[rank - 1]) + " of the chosen slice");
    }
    data[k] = (data[k] * scale + offset) * to_mps;
  }
  return data;
}

// Reverses a decreasing axis (and the data along it) so both axes increase.
void make_increasing(Axis& xa, Axis& ya, std::vector<Vec2>& values) {
  const std::size_t nx = xa.values.size();
  const std::size_t ny = ya.values.size();
  if (nx > 1 && xa.values[1] < xa.values[0]) {
    std::reverse(xa.values.begin(), xa.values.end());
    for (std::size_t j = 0; j < ny; ++j) {
      std::reverse(values.begin() + std::ptrdiff_t(j * nx),
                   values.begin() + std::ptrdiff_t((j + 1) * nx));
    }
  }
  if (ny > 1 && ya.values[1] < ya.values[0]) {
    std::reverse(ya.values.begin(), ya.values.end());
    for (std::size_t j = 0; j < ny / 2; ++j) {
      std::swap_ranges(values.begin() + std::ptrdiff_t(j * nx),
                       values.begin() + std::ptrdiff_t((j + 1) * nx),
                       values.begin() + std::ptrdiff_t((ny - 1 - j) * nx));
    }
  }
}

}  // namespace

DriftSource read_drift_netcdf(const fs::path& path, const DriftLoadOptions& options) {
  const NcFile f(path);
  const auto [u, v] = find_components(f, options);
  const std::vector<int> dims = f.dimensions(u);
  if (dims.size() < 2) {
    fail(ErrorCode::kFormat, path, "variable '" + f.name(u) + "' has fewer than 2 dimensions");
  }
  if (f.dimensions(v) != dims) {
    fail(ErrorCode::kFormat, path,
         "variables '" + f.name(u) + "' and '" + f.name(v) + "' have different dimensions");
  }
  // The grid is refused by its size before anything is allocated for it: a NetCDF-4 file of a
  // few kB may declare a variable of any size whose unwritten chunks read as fill values.
  const auto side = [&](int dim) {
    return static_cast<std::int64_t>(std::min<std::size_t>(f.length(dim), std::size_t{1} << 40));
  };
  check_grid_size(side(dims[dims.size() - 1]), side(dims[dims.size() - 2]),
                  path.string() + ": drift variable '" + f.name(u) + "'");
  Axis ya = read_axis(f, dims[dims.size() - 2], false);
  Axis xa = read_axis(f, dims[dims.size() - 1], true);
  if (xa.degrees != ya.degrees) {
    fail(ErrorCode::kFormat, path, "one coordinate is in degrees and the other is not");
  }
  const std::vector<double> ud = read_component(f, u, dims, options);
  const std::vector<double> vd = read_component(f, v, dims, options);
  DriftSource out;
  out.grid.values.resize(ud.size());
  for (std::size_t k = 0; k < ud.size(); ++k) out.grid.values[k] = {ud[k], vd[k]};
  make_increasing(xa, ya, out.grid.values);
  for (double& x : xa.values) x *= xa.metres_per_unit;
  for (double& y : ya.values) y *= ya.metres_per_unit;
  out.grid.xs = std::move(xa.values);
  out.grid.ys = std::move(ya.values);
  out.frame = xa.degrees ? SourceFrame::kGeographic : SourceFrame::kWorld;
  if (xa.degrees) out.grid.x_period = longitude_period(out.grid.xs);
  validate_sampled_drift(out.grid, path.string());
  return out;
}

}  // namespace ghpf::io::detail
