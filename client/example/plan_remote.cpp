// Loads a workspace file into a running c2g server and plans one motion on it.
//   plan_remote ROBOT WORKSPACE_FILE START(a,b[,c]) GOAL(a,b[,c]) [PLANNER]
// The DDS domain comes from C2G_DOMAIN_ID (default 0); traffic stays on this machine.
#include <c2g/client/client.hpp>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

static std::vector<double> parse(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
  return v;
}

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: plan_remote ROBOT WORKSPACE_FILE START GOAL [PLANNER]\n";
    return 2;
  }
  std::ifstream f(argv[2], std::ios::binary);
  if (!f) {
    std::cerr << "cannot read " << argv[2] << "\n";
    return 2;
  }
  c2g::WorkspaceUpload up;
  up.robot = argv[1];
  up.name = argv[2];
  up.data.assign(std::istreambuf_iterator<char>(f), {});

  c2g::Client client;
  if (!client.connect(10.0)) {
    std::cerr << client.last_error() << "\n";
    return 1;
  }
  auto ws = client.load_workspace(up);
  if (ws.status != c2g::Status::kOk) {
    std::cerr << c2g::to_string(ws.status) << ": " << ws.message << "\n";
    return 1;
  }
  c2g::PlanParams params;
  if (argc > 5) params.planner = argv[5];
  auto r = client.plan(ws.workspace_id, parse(argv[3]), {parse(argv[4])}, params);
  std::cout << c2g::to_string(r.status) << " (" << r.round_trip_ms << " ms)";
  if (!r.results.empty())
    std::cout << ": " << r.results[0].trajectory.size() << " waypoints, length " << r.results[0].length
              << (r.results[0].verified ? ", verified" : ", not verified")
              << (r.results[0].repaired ? ", repaired" : "");
  std::cout << "\n";
  return r.status == c2g::Status::kOk ? 0 : 1;
}
