// sbmpc_imazu: the Imazu encounter set (cases 1-21; case 22 of the public colav-simulator
// files is a duplicate of 15 and is skipped) through the SB-MPC core in closed loop with
// the libs/marine own ship. Geometry from the colav-simulator Imazu files (data/imazu) with all
// distances and speeds halved (own ship 5 m/s instead of 10 m/s, which the Telemetron
// model cannot reach); halving both keeps every bearing and time of the encounters.
// Obstacles keep course and speed (non-cooperating). Prints a Markdown table.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../test/closed_loop.hpp"
#include "pelorus/marine/vessel_params.hpp"

using namespace pelorus;
using namespace pelorus::sbmpc;

struct Ts {
  double dn, de, u, chi_deg;
};
struct Case {
  int id;
  const char* type;
  std::vector<Ts> ships;
};

int main(int argc, char** argv) {
  const std::vector<Case> cases = {
      {1, "HO", {{13060, 0, 10, 180}}},
      {2, "CR_GW", {{7060, 7000, 10, 270}}},
      {3, "OT_ing", {{2060, 0, 5, 0}}},
      {4, "CR_SO", {{2560, -5500, 10, 40}}},
      {5, "MS", {{7060, 7000, 10, 270}, {14120, 0, 10, 180}}},
      {6, "MS", {{2560, 5000, 10, 320}, {860, 2700, 10, 342}}},
      {7, "MS", {{2560, 5000, 9, 320}, {2060, 0, 5, 0}}},
      {8, "MS", {{7060, -7000, 10, 90}, {14120, 0, 10, 180}}},
      {9, "MS", {{7060, 7000, 10, 270}, {810, 2950, 10, 345}}},
      {10, "MS", {{7060, 7000, 10, 270}, {710, -2750, 10, 45}}},
      {11, "MS", {{7060, -7000, 10, 90}, {810, 2950, 10, 345}}},
      {12, "MS", {{2560, 5000, 9, 320}, {710, -2750, 10, 45}, {14120, 0, 10, 180}}},
      {13, "MS", {{2560, -5500, 10, 40}, {710, -2750, 10, 45}, {14120, 0, 10, 180}}},
      {14, "MS", {{2200, 5000, 10, 320}, {500, 2700, 10, 342}, {5700, 6400, 10, 270}}},
      {15, "MS", {{2200, 5000, 10, 320}, {1700, 0, 5, 0}, {5700, 6400, 10, 270}}},
      {16, "MS", {{7060, -7000, 10, 90}, {710, -2750, 10, 45}, {7060, 7000, 10, 270}}},
      {17, "MS", {{2200, 5000, 10, 320}, {1700, 0, 5, 0}, {350, -2750, 10, 45}}},
      {18, "MS", {{2200, 5000, 10, 320}, {500, 2700, 10, 342}, {10200, 4500, 10, 225}}},
      {19, "MS", {{350, -2450, 10, 45}, {500, 2700, 10, 342}, {10200, 4500, 10, 225}}},
      {20, "MS", {{500, 2700, 10, 342}, {1700, 0, 5, 0}, {5700, 6400, 10, 270}}},
      {21, "MS", {{350, -2450, 10, 45}, {500, 2700, 10, 342}, {5700, 6400, 10, 270}}},
  };
  // Optional: `sbmpc_imazu K_COLL` to study the collision weight (default 1).
  Params p;
  if (argc > 1) p.k_coll = std::atof(argv[1]);
  std::printf(
      "| case | type | min distance [m] | >= d_safe | first manoeuvre [s] | first action |"
      " max offset [deg] | min speed factor |\n|---|---|---|---|---|---|---|---|\n");
  int ok = 0;
  for (const Case& c : cases) {
    std::vector<test::Target> tg;
    uint64_t id = 1;
    for (const Ts& s : c.ships) {
      test::Target t;
      t.id = id++;
      t.n = 0.5 * s.dn;
      t.e = 0.5 * s.de;
      t.speed = 0.5 * s.u;
      t.course = s.chi_deg * kDeg;
      tg.push_back(t);
    }
    Sbmpc mpc(p, marine::telemetron_params());
    const test::RunResult r = test::run_closed_loop(mpc, tg, 1000, 5.0, 0.0);
    const char* side = r.t_first_manoeuvre < 0 ? "none"
                       : r.first_offset > 0    ? "starboard"
                       : r.first_offset < 0    ? "port"
                                               : "speed only";
    const bool clear = r.min_dist >= p.d_safe_m;
    ok += clear;
    std::printf("| %d | %s | %.0f | %s | %.0f | %s %+.0f deg, u %.1f | %.0f | %.1f |\n", c.id,
                c.type, r.min_dist, clear ? "yes" : "no", r.t_first_manoeuvre, side,
                r.first_offset / kDeg, r.first_speed_factor, r.max_abs_offset / kDeg,
                r.min_speed_factor);
  }
  std::printf(
      "\n%d of %zu cases keep >= d_safe = %.1f m (hull-to-centre distance, obstacle "
      "L = 10 m)\n",
      ok, cases.size(), p.d_safe_m);
  return 0;
}
