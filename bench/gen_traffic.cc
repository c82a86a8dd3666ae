// roadtest-gen-traffic: writes deterministic synthetic dense traffic as a
// track CSV (bench/traffic.h has the model). Exit 0 written, 2 bad options or
// write error.
//
//   roadtest-gen-traffic --vessels 1000 --rows 10000000 --out /tmp/rt-1e7.csv
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "bench/traffic.h"

namespace {

int Main(int argc, char** argv) {
  CLI::App app{
      "roadtest-gen-traffic: deterministic synthetic dense traffic as a roadtest track CSV"};
  roadtest::bench::TrafficOptions o;
  std::string out_path;
  app.add_option("--vessels", o.vessels, "Number of vessels")->capture_default_str();
  app.add_option("--rows", o.rows, "Total rows; duration = rows / vessels ticks of 1 s")
      ->capture_default_str();
  app.add_option("--density", o.density_per_km2,
                 "Vessels per km^2 (0.04: ~3.9 neighbours within R_detect = 5556 m)")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "PRNG seed (same seed, same bytes on every platform)")
      ->capture_default_str();
  app.add_option("--out", out_path, "Output file (default: stdout)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::FILE* out = stdout;
  try {
    roadtest::bench::TrafficGenerator check(o);  // validate before creating the file
  } catch (const std::invalid_argument& e) {
    std::cerr << "roadtest-gen-traffic: " << e.what() << "\n";
    return 2;
  }
  if (!out_path.empty()) {
    out = std::fopen(out_path.c_str(), "wb");
    if (out == nullptr) {
      std::cerr << "roadtest-gen-traffic: " << out_path << ": cannot open for writing\n";
      return 2;
    }
  }
  const bool ok = roadtest::bench::WriteTrafficCsv(o, out);
  if (out != stdout && std::fclose(out) != 0) {
    std::cerr << "roadtest-gen-traffic: " << out_path << ": write error\n";
    return 2;
  }
  if (!ok) {
    std::cerr << "roadtest-gen-traffic: " << (out_path.empty() ? "stdout" : out_path)
              << ": write error\n";
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "roadtest-gen-traffic: " << e.what() << "\n";
    return 2;
  }
}
