// c2g-discovery: a Fast DDS discovery server (Debian ships no `fastdds` tool). It only brokers discovery:
// participants configured as its clients (docker/fastdds_discovery_client.xml) then exchange data directly.
//   c2g-discovery [--profile FILE] [--profile-name NAME]
#include <CLI/CLI.hpp>
#include <csignal>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <iostream>
#include <thread>

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c2g-discovery: Fast DDS discovery server for c2g deployments"};
  std::string profile = "docker/fastdds_discovery_server.xml", name = "c2g_discovery_server";
  app.add_option("--profile", profile, "XML file with a SERVER participant profile")->capture_default_str();
  app.add_option("--profile-name", name, "participant profile name")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  using namespace eprosima::fastdds::dds;
  auto* f = DomainParticipantFactory::get_instance();
  if (f->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK) {
    std::cerr << "c2g-discovery: cannot load " << profile << "\n";
    return 1;
  }
  DomainParticipant* p = f->create_participant_with_profile(0, name);
  if (p == nullptr) {
    std::cerr << "c2g-discovery: cannot create participant from profile " << name << "\n";
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cout << "c2g-discovery: serving discovery (profile " << name << ")" << std::endl;
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  f->delete_participant(p);
  return 0;
}
