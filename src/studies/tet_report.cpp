// SPDX-License-Identifier: MIT
#include "studies/tet_report.hpp"

#include "constants/parameters.hpp"
#include "geometry/apex.hpp"
#include "geometry/existence_interval.hpp"
#include "geometry/tetra_quality.hpp"
#include "io/atomic_file.hpp"
#include "io/parse_number.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sliverkit::studies {

using io::InputError;

using namespace geometry;
using geometry::DihedralConvention;
using geometry::kEdges;

WeightedPoint<Exact> parse_weighted_point(const std::string& text, const std::string& what) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == ',') {
      parts.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  parts.push_back(cur);
  if (parts.size() != 3 && parts.size() != 4)
    throw InputError(what + " " + io::quoted_text(text) + " must be x,y,z or x,y,z,weight (got " +
                     std::to_string(parts.size()) + " numbers)");
  std::array<Exact, 4> v{0, 0, 0, 0};
  for (size_t i = 0; i < parts.size(); ++i) {
    try {
      v[i] = io::parse_rational(parts[i]);
    } catch (const io::ParseError& e) {
      throw InputError(what + ": " + e.what());
    }
  }
  return {{v[0], v[1], v[2]}, v[3]};
}

TetInput rounded_to_doubles(TetInput in) {
  const auto r = [](const Exact& x) { return Exact(geometry::nearest_double(x)); };
  const auto round = [&](WeightedPoint<Exact>& w) { w = {{r(w.point.x), r(w.point.y), r(w.point.z)}, r(w.weight)}; };
  for (auto& p : in.tet) round(p);
  for (auto& p : in.others) round(p);
  return in;
}

namespace {

std::string point_name(int i) { return std::string(1, "pqrs"[i]); }

double dec(const Exact& x) { return geometry::nearest_double(x); }

nlohmann::json exact_json(const Exact& x) { return {{"exact", to_string(x)}, {"decimal", dec(x)}}; }

nlohmann::json vec_json(const Vec3<Exact>& v) {
  return {{"exact", {to_string(v.x), to_string(v.y), to_string(v.z)}},
          {"decimal", {dec(v.x), dec(v.y), dec(v.z)}}};
}

nlohmann::json interval_json(const RealInterval<Exact>& w) {
  nlohmann::json j;
  j["empty"] = w.empty;
  j["lo"] = w.lo ? exact_json(*w.lo) : nlohmann::json("-inf");
  j["hi"] = w.hi ? exact_json(*w.hi) : nlohmann::json("+inf");
  return j;
}

/// sqrt of a non-negative rational, as a double (for display only).
double root(const Exact& x) { return std::sqrt(std::max(0.0, dec(x))); }

}  // namespace

void validate(const TetInput& in, bool allow_any_weight) {
  if (!constants::omega0_in_range(in.omega0))
    throw InputError("omega0 must lie in (0, 1/2), got " + to_string(in.omega0));
  std::vector<WeightedPoint<Exact>> all(in.tet.begin(), in.tet.end());
  all.insert(all.end(), in.others.begin(), in.others.end());
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j)
      if (all[i].point == all[j].point)
        throw InputError("points " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                         " coincide");
  auto q = geometry::tetra_quality<Exact>({in.tet[0].point, in.tet[1].point, in.tet[2].point, in.tet[3].point});
  if (!q) throw InputError(std::string("degenerate tetrahedron: ") + q.reason());
  if (allow_any_weight) return;
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].weight < 0)
      throw InputError("weight of point " + std::to_string(i + 1) + " is negative (" +
                       to_string(all[i].weight) + "); the paper's weights lie in W(p) = [0, omega0^2 N(p)^2]");
    std::vector<Vec3<Exact>> nb;
    for (size_t j = 0; j < all.size(); ++j)
      if (j != i) nb.push_back(all[j].point);
    auto w = weight_interval(all[i].point, nb, in.omega0);
    if (!w->contains(all[i].weight))
      throw InputError("weight of point " + std::to_string(i + 1) + " (" + to_string(all[i].weight) +
                       ") exceeds omega0^2 N(p)^2 = " + to_string(*w->hi) + " (Weight Property [" +
                       to_string(in.omega0) + "])");
  }
}

nlohmann::json tet_report(const TetInput& in) {
  using nlohmann::json;
  json r;
  r["omega0"] = exact_json(in.omega0);
  for (int i = 0; i < 4; ++i)
    r["points"].push_back({{"name", point_name(i)}, {"point", vec_json(in.tet[i].point)},
                           {"weight", exact_json(in.tet[i].weight)}});
  for (const auto& u : in.others)
    r["others"].push_back({{"point", vec_json(u.point)}, {"weight", exact_json(u.weight)}});

  const std::array<Vec3<Exact>, 4> v{in.tet[0].point, in.tet[1].point, in.tet[2].point, in.tet[3].point};
  const auto q = geometry::tetra_quality(v).value();
  json& t = r["tetrahedron"];
  t["volume"] = exact_json(Exact(q.volume6 / 6));
  t["orientation"] = sign_of(q.volume6) == Sign::positive ? "positive" : "negative";
  t["shortest_edge"] = {{"edge", point_name(kEdges[q.shortest_edge][0]) + point_name(kEdges[q.shortest_edge][1])},
                        {"L2", exact_json(q.shortest_edge2)}, {"L", root(q.shortest_edge2)}};
  t["sigma"] = {{"sigma2", exact_json(q.sigma.square)}, {"sign", to_int(q.sigma.sign)},
                {"sigma", q.sigma.to_double()}, {"definition", "sigma = V / L^3 (signed)"}};
  const auto circ = circumsphere(v[0], v[1], v[2], v[3]).value();
  t["circumsphere"] = {{"centre", vec_json(circ.point)}, {"X2", exact_json(circ.weight)}};
  t["radius_edge"] = {{"ratio2", exact_json(q.radius_edge2)}, {"ratio", root(q.radius_edge2)}};
  for (int e = 0; e < 6; ++e) {
    const auto& a = q.dihedral[e];
    t["dihedral"].push_back({{"edge", point_name(kEdges[e][0]) + point_name(kEdges[e][1])},
                             {"sin2", exact_json(a.sin2)}, {"cos_sign", to_int(a.cos_sign)},
                             {"degrees", a.degrees()}, {"folded_degrees", a.folded_degrees()}});
  }
  for (auto conv : {DihedralConvention::true_angle, DihedralConvention::folded}) {
    const int e = q.min_dihedral_edge(conv);
    t["min_dihedral"][to_string(conv)] = {
        {"edge", point_name(kEdges[e][0]) + point_name(kEdges[e][1])},
        {"degrees", q.min_dihedral_degrees(conv)}};
  }
  const auto z = orthosphere(in.tet[0], in.tet[1], in.tet[2], in.tet[3]).value();
  t["orthosphere"] = {{"centre", vec_json(z.point)}, {"Z2", exact_json(z.weight)}};
  json emptiness = json::array();
  for (const auto& u : in.others) emptiness.push_back(exact_json(power_distance(z, u)));
  t["orthosphere"]["power_distance_to_others"] = emptiness;

  for (int i = 0; i < 4; ++i) {
    // apex i over the face of the other three, in cyclic order
    const auto& p = in.tet[i];
    const auto& a = in.tet[(i + 1) % 4];
    const auto& b = in.tet[(i + 2) % 4];
    const auto& c = in.tet[(i + 3) % 4];
    const auto f = apex_frame(p.point, a, b, c).value();
    json ap;
    ap["apex"] = point_name(i);
    ap["face"] = point_name((i + 1) % 4) + point_name((i + 2) % 4) + point_name((i + 3) % 4);
    ap["D2"] = exact_json(f.D2);
    ap["D"] = root(f.D2);
    ap["E2"] = exact_json(f.E2);
    ap["E"] = root(f.E2);
    ap["face_circumradius2"] = exact_json(f.circumcircle.weight);  // "Y" of Claims 5, 14
    ap["face_circumcentre"] = vec_json(f.circumcircle.point);
    ap["face_orthoradius2"] = exact_json(f.orthocircle.weight);    // "Y" of Claims 12, 13
    ap["face_orthocentre"] = vec_json(f.orthocircle.point);
    ap["H0_times_D"] = exact_json(f.HD0);
    ap["H0"] = dec(f.HD0) / root(f.D2);
    ap["HP_times_D"] = exact_json(f.HD(p.weight));
    ap["HP"] = dec(f.HD(p.weight)) / root(f.D2);
    ap["claim13_law"] = "H(P) D = H(0) D - P^2/2";
    ap["D_over_face_circumradius"] = root(f.D2) / root(f.circumcircle.weight);  // Claim 5
    const auto w = existence_interval(p.point, a, b, c, in.others, in.omega0).value();
    ap["weight_interval"] = interval_json(w.weight);
    ap["existence_interval_unrestricted"] = interval_json(w.unrestricted);
    ap["existence_interval"] = interval_json(w.in_weight);
    ap["existence_width"] = exact_json(w.width());
    r["apices"].push_back(ap);
  }
  return r;
}

namespace {

std::string fmt(const nlohmann::json& x) {
  std::ostringstream os;
  os << std::setprecision(12);
  if (x.is_object() && x.contains("exact")) {
    const auto& e = x["exact"];
    if (e.is_array()) {
      os << "(" << e[0].get<std::string>() << ", " << e[1].get<std::string>() << ", "
         << e[2].get<std::string>() << ")  ~ (" << x["decimal"][0].get<double>() << ", "
         << x["decimal"][1].get<double>() << ", " << x["decimal"][2].get<double>() << ")";
    } else {
      os << e.get<std::string>();
      if (e.get<std::string>().find('/') != std::string::npos) os << "  ~ " << x["decimal"].get<double>();
    }
  } else if (x.is_number_float()) {
    os << x.get<double>();
  } else if (x.is_string()) {
    os << x.get<std::string>();
  } else {
    os << x.dump();
  }
  return os.str();
}

std::string fmt_interval(const nlohmann::json& w) {
  if (w["empty"].get<bool>()) return "empty";
  return "[" + fmt(w["lo"]) + ", " + fmt(w["hi"]) + "]";
}

}  // namespace

std::string render_tet_report(const nlohmann::json& r) {
  std::ostringstream os;
  os << "Weighted tetrahedron (exact rationals; '~' gives the nearest double)\n";
  for (const auto& p : r["points"])
    os << "  " << p["name"].get<std::string>() << " = " << fmt(p["point"]) << "   weight P^2 = "
       << fmt(p["weight"]) << "\n";
  if (r.contains("others")) os << "  plus " << r["others"].size() << " other weighted points\n";
  os << "  omega0 = " << fmt(r["omega0"]) << "\n\n";
  const auto& t = r["tetrahedron"];
  os << "Shape (independent of the weights)\n"
     << "  volume V            = " << fmt(t["volume"]) << "  (" << t["orientation"].get<std::string>() << " orientation)\n"
     << "  shortest edge " << t["shortest_edge"]["edge"].get<std::string>() << "    L^2 = "
     << fmt(t["shortest_edge"]["L2"]) << "\n"
     << "  sigma^2 = V^2/L^6   = " << fmt(t["sigma"]["sigma2"]) << "   sigma = " << fmt(t["sigma"]["sigma"]) << "\n"
     << "  circumsphere        centre " << fmt(t["circumsphere"]["centre"]) << "\n"
     << "                      X^2 = " << fmt(t["circumsphere"]["X2"]) << "\n"
     << "  radius-edge (X/L)^2 = " << fmt(t["radius_edge"]["ratio2"]) << "   X/L = " << fmt(t["radius_edge"]["ratio"]) << "\n"
     << "  dihedral angles (exact sin^2, sign of cos; degrees true / folded):\n";
  for (const auto& d : t["dihedral"])
    os << "    " << d["edge"].get<std::string>() << ": sin^2 = " << fmt(d["sin2"]) << ", cos "
       << (d["cos_sign"].get<int>() > 0 ? ">0" : d["cos_sign"].get<int>() < 0 ? "<0" : "=0") << ", "
       << fmt(d["degrees"]) << " / " << fmt(d["folded_degrees"]) << " deg\n";
  os << "  min dihedral: true " << fmt(t["min_dihedral"]["true"]["degrees"]) << " deg at "
     << t["min_dihedral"]["true"]["edge"].get<std::string>() << "; folded (CGAL's convention) "
     << fmt(t["min_dihedral"]["folded"]["degrees"]) << " deg at "
     << t["min_dihedral"]["folded"]["edge"].get<std::string>() << "\n\n";
  os << "Orthosphere of the four weighted points\n"
     << "  centre z = " << fmt(t["orthosphere"]["centre"]) << "\n"
     << "  Z^2      = " << fmt(t["orthosphere"]["Z2"]) << "\n";
  if (!t["orthosphere"]["power_distance_to_others"].empty()) {
    os << "  power distances to the other points (>= 0: empty):";
    for (const auto& x : t["orthosphere"]["power_distance_to_others"]) os << " " << fmt(x);
    os << "\n";
  }
  for (const auto& a : r["apices"]) {
    os << "\nApex " << a["apex"].get<std::string>() << " over face " << a["face"].get<std::string>() << "\n"
       << "  D^2 = " << fmt(a["D2"]) << "   (D = " << fmt(a["D"]) << ")\n"
       << "  E^2 = " << fmt(a["E2"]) << "   (E = " << fmt(a["E"]) << ")\n"
       << "  circumradius^2 of the face (Y of Claims 5, 14) = " << fmt(a["face_circumradius2"]) << "\n"
       << "  orthocircle radius^2 of the face (Y of Claims 12, 13) = " << fmt(a["face_orthoradius2"]) << "\n"
       << "  Claim 13: H(P) D = H(0) D - P^2/2 with H(0) D = " << fmt(a["H0_times_D"])
       << "   (H(0) = " << fmt(a["H0"]) << ")\n"
       << "  at the current weight: H(P) D = " << fmt(a["HP_times_D"]) << "   (H(P) = " << fmt(a["HP"]) << ")\n"
       << "  D/Y (Claim 5) = " << fmt(a["D_over_face_circumradius"]) << "\n"
       << "  W(p) = " << fmt_interval(a["weight_interval"]) << "\n"
       << "  weights with empty orthosphere: " << fmt_interval(a["existence_interval_unrestricted"]) << "\n"
       << "  W_qrs = " << fmt_interval(a["existence_interval"]) << "   |W_qrs| = " << fmt(a["existence_width"]) << "\n";
  }
  return os.str();
}

}  // namespace sliverkit::studies
