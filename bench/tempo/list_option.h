// The tempo benchmarks' list options: "A:B:STEP" (from A to B) or "X,Y,Z".
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

inline std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  if (s.find(':') != std::string::npos) {
    double a = 0, b = 0, st = 1;
    std::sscanf(s.c_str(), "%lf:%lf:%lf", &a, &b, &st);
    for (double x = a; x <= b + 1e-9; x += st) out.push_back(x);
    return out;
  }
  std::size_t p = 0;
  while (p < s.size()) {
    const std::size_t q = s.find(',', p);
    out.push_back(std::atof(s.substr(p, q == std::string::npos ? std::string::npos : q - p).c_str()));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}
