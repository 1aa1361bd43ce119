// DDS Security of the planning service with real participants on loopback: a server (child process) and clients
// here, with identities made by scripts/make_security.sh in a temporary folder.
#include "c2g/protocol/security.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "c2g/msg/c2gPubSubTypes.h"
#include "c2g/protocol/dds.hpp"
#include "loopback_capture.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using S = Status;

// Keystores shared by the tests: "main" (server srv; clients alice and bob; observer watch, which may only read
// the status topic) and "rogue" (its own CAs, with a client also named alice).
fs::path g_root;
fs::path ks(const std::string& store, const std::string& name) { return g_root / store / name; }

void make_keystore(const std::string& store, const std::string& identities) {
  std::string cmd = std::string("bash " C2G_SOURCE_DIR "/scripts/make_security.sh ") + (g_root / store).string() + " " +
                    identities + " > /dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
}

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("C2G_SECURITY_DIR");  // "no security folder" must mean none, here and in the server processes
    char tmpl[] = "/tmp/c2g-security-test-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    g_root = tmpl;
    make_keystore("main", "server:srv client:alice client:bob observer:watch");
    make_keystore("main", "client:carol");  // a second run adds to the same CAs
    make_keystore("rogue", "client:alice");
    // alice's own certificate and key (right identity CA) with permissions the rogue permissions CA signed.
    fs::create_directories(ks("forged", "alice"));
    for (const char* f : {"identity_ca.pem", "cert.pem", "key.pem"})
      fs::copy_file(ks("main", "alice") / f, ks("forged", "alice") / f);
    for (const char* f : {"permissions_ca.pem", "governance.p7s", "permissions.p7s"})
      fs::copy_file(ks("rogue", "alice") / f, ks("forged", "alice") / f);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(g_root, ec);
  }

  void start_server(const fs::path& security, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--status-period", "0.2"};
    args.insert(args.end(), extra.begin(), extra.end());
    if (!security.empty()) args.insert(args.end(), {"--security", security.string()});
    server_ = std::make_unique<ServerProcess>(args);
    server_->start();
    ASSERT_TRUE(server_->running());
  }
  void SetUp() override { start_server(ks("main", "srv")); }

 public:
  static ClientOptions options(const fs::path& security) {
    ClientOptions o = client_options();
    o.dds.security_dir = security.string();
    o.dds.intraprocess = false;  // every participant of this process talks through the transports
    return o;
  }

 protected:
  // Requests the server counted, read from its status topic by a client allowed to read it.
  static uint64_t server_requests(Client& reader) {
    std::this_thread::sleep_for(std::chrono::milliseconds(600));  // three status periods
    auto servers = reader.servers();
    return servers.empty() ? ~uint64_t{0} : servers[0].status.requests;
  }

  std::unique_ptr<ServerProcess> server_;
};

// An unsecured participant with readers on the request and reply topics: what a stranger on the network sees.
class Sniffer : public fdds::DataReaderListener {
 public:
  Sniffer() {
    dds::ParticipantOptions po;
    po.domain = test_domain();
    po.intraprocess = false;
    std::string error;
    p_ = dds::create_participant(po, &error);
    if (!p_) throw std::runtime_error(error);
    fdds::TypeSupport treq(new msg::RequestPubSubType());
    fdds::TypeSupport trep(new msg::ReplyPubSubType());
    treq.register_type(p_);
    trep.register_type(p_);
    // Requests and replies travel in per-server and per-client partitions: read the default one and every other.
    fdds::SubscriberQos any = fdds::SUBSCRIBER_QOS_DEFAULT;
    any.partition().push_back("*");
    auto* req = p_->create_topic(dds::kRequestTopic, treq.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* rep = p_->create_topic(dds::kReplyTopic, trep.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    for (auto* sub : {p_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT), p_->create_subscriber(any)}) {
      if (!sub || !req || !rep) throw std::runtime_error("sniffer: cannot create topics");
      sub->create_datareader(req, dds::rpc_reader_qos(), this);
      sub->create_datareader(rep, dds::rpc_reader_qos(), this);
    }
  }
  ~Sniffer() override { dds::delete_participant(p_); }

  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    if (r->get_topicdescription()->get_name() == dds::kRequestTopic) {
      msg::Request m;
      while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) requests++;
    } else {
      msg::Reply m;
      while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) replies++;
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change > 0) matched++;
  }

  std::atomic<int> requests{0}, replies{0}, matched{0};

 private:
  fdds::DomainParticipant* p_ = nullptr;
};

// Loads a workspace and plans once; returns the plan's status.
S load_and_plan(Client& c) {
  auto ws = c.load_workspace(planar_upload(7));
  if (ws.status != S::kOk) return ws.status;
  auto r = c.plan(ws.workspace_id, {1.57, 0}, {{-1.57, 0.5}}, {});
  if (r.status == S::kOk && (r.results.size() != 1 || !r.results[0].verified)) return S::kInternalError;
  return r.status;
}

TEST_F(Security, SecuredClientPlansThroughSecuredServer) {
  Client alice(options(ks("main", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error() << "\nserver log:\n" << server_->log();
  EXPECT_EQ(load_and_plan(alice), S::kOk);
  EXPECT_EQ(server_requests(alice), 2u);
  Client carol(options(ks("main", "carol")));  // made by the second run of the script
  ASSERT_TRUE(carol.connect(30.0)) << carol.last_error();
  EXPECT_EQ(load_and_plan(carol), S::kOk);
}

// A Fast DDS profile with UDP on 127.0.0.1 only (no shared memory), so that the exchange crosses the wire.
std::string udp_only_profile() {
  fs::path p = g_root / "udp_only.xml";
  if (!fs::exists(p)) {
    std::ofstream(p) << R"(<?xml version="1.0" encoding="UTF-8"?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp_lo</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="udp_only" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>udp_lo</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList>
      </builtin>
    </rtps>
  </participant>
</profiles>
)";
  }
  return p.string();
}

struct Captured {
  bool saw_marker = false;
  uint64_t udp_bytes = 0, drops = 0, image_bytes = 0;
};

// Uploads a picture whose pixel rows carry a random 48-byte marker (grey values >= 128: free) eight times and
// plans on it, UDP only, while capturing the domain's UDP payloads. "" = the capture is not allowed here.
std::string capture_exchange(ServerProcess& server, const fs::path& client_security, Captured* out) {
  std::mt19937 rng(std::random_device{}());
  std::vector<uint8_t> marker(48);
  for (auto& b : marker) b = static_cast<uint8_t>(128 + rng() % 128);
  WorkspaceUpload up = planar_upload(3);
  const std::size_t header = up.data.size() - 256 * 256;
  for (int row = 4; row < 256; row += 32) std::copy(marker.begin(), marker.end(), up.data.begin() + header + row * 256);
  out->image_bytes = up.data.size();

  LoopbackCapture cap(test_domain(), marker);
  std::string why;
  if (!cap.start(&why)) return why;
  ClientOptions o = Security::options(client_security);
  o.dds.profile_file = udp_only_profile();
  Client c(o);
  EXPECT_TRUE(c.connect(30.0)) << c.last_error() << "\nserver log:\n" << server.log();
  auto ws = c.load_workspace(up);
  EXPECT_EQ(ws.status, S::kOk) << ws.message;
  EXPECT_EQ(c.plan(ws.workspace_id, {1.57, 0}, {{-1.57, 0.5}}, {}).status, S::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  cap.stop();
  out->saw_marker = cap.saw_needle();
  out->udp_bytes = cap.domain_udp_bytes();
  out->drops = cap.drops();
  return "";
}

// A capture that lost packets proves nothing either way: it is taken again (at most three times) rather than trusted.
std::string capture_lossless(ServerProcess& server, const fs::path& client_security, Captured* out) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    *out = Captured{};
    std::string skip = capture_exchange(server, client_security, out);
    if (!skip.empty() || out->drops == 0) return skip;
  }
  return "";
}

TEST_F(Security, CapturedUdpOfASecuredExchangeHasNoPlaintextWorkspace) {
  server_.reset();
  start_server(ks("main", "srv"), {"--dds-profile", udp_only_profile()});
  Captured c;
  std::string skip = capture_lossless(*server_, ks("main", "alice"), &c);
  if (!skip.empty()) GTEST_SKIP() << skip;
  EXPECT_GT(c.udp_bytes, c.image_bytes) << "the upload did not cross UDP";
  EXPECT_EQ(c.drops, 0u) << "the capture lost packets";
  EXPECT_FALSE(c.saw_marker) << "workspace bytes travelled in the clear";
}

// The capture is not blind: without security the marker shows.
TEST_F(Security, CapturedUdpOfAnUnsecuredExchangeShowsTheWorkspace) {
  server_.reset();
  start_server("", {"--dds-profile", udp_only_profile()});
  Captured c;
  std::string skip = capture_lossless(*server_, "", &c);
  if (!skip.empty()) GTEST_SKIP() << skip;
  EXPECT_GT(c.udp_bytes, c.image_bytes);
  EXPECT_TRUE(c.saw_marker);
}

TEST(SecurityKeystore, ExistingNameIsRefused) {
  char tmpl[] = "/tmp/c2g-security-keystore-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  std::string script = "bash " C2G_SOURCE_DIR "/scripts/make_security.sh " + std::string(tmpl);
  ASSERT_EQ(std::system((script + " client:dora > /dev/null").c_str()), 0);
  EXPECT_NE(std::system((script + " client:dora > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system((script + " client:../up > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system((script + " admin:eve > /dev/null 2>&1").c_str()), 0);
  EXPECT_FALSE(fs::exists(fs::path(tmpl) / "eve"));
  fs::remove_all(tmpl);
}

TEST_F(Security, StrangerWithoutCredentialsGetsNoReplyAndSeesNothing) {
  {
    Client stranger(options(""));
    EXPECT_FALSE(stranger.connect(6.0)) << "an unauthenticated client matched the secured server";
  }  // gone before the sniffer starts: the two unsecured participants would match each other
  Sniffer sniffer;
  Client alice(options(ks("main", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error();
  EXPECT_EQ(load_and_plan(alice), S::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(sniffer.matched.load(), 0);
  EXPECT_EQ(sniffer.requests.load(), 0);
  EXPECT_EQ(sniffer.replies.load(), 0);
  EXPECT_EQ(server_requests(alice), 2u);  // alice's two; none from the stranger
}

// The sniffer is not blind: against an unsecured server it sees both requests and replies.
TEST_F(Security, SnifferSeesAnUnsecuredExchange) {
  server_.reset();
  start_server("");
  Sniffer sniffer;
  Client plain(options(""));
  ASSERT_TRUE(plain.connect(20.0)) << plain.last_error();
  EXPECT_EQ(load_and_plan(plain), S::kOk);
  // Writers made on first use (the request writer, the per-client reply writer) may send before they matched the
  // sniffer; a second exchange after a pause goes through writers that have. The pauses are 2 s: 0.5 s was too short
  // once in three ctest -j2 runs on 2026-12-20 (the sniffer had matched no reply writer yet).
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(load_and_plan(plain), S::kOk);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_GE(sniffer.matched.load(), 2);
  EXPECT_GE(sniffer.requests.load(), 1);
  EXPECT_GE(sniffer.replies.load(), 1);
}

TEST_F(Security, CertificateFromAnotherCaIsRejected) {
  Client rogue(options(ks("rogue", "alice")));
  EXPECT_FALSE(rogue.connect(6.0)) << "a certificate of another identity CA was accepted";
  Client alice(options(ks("main", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error();
  EXPECT_EQ(server_requests(alice), 0u);
}

// Right certificate, permissions signed by another permissions CA (that allow everything): the server checks the
// permissions document against its own permissions CA and does not match the client.
TEST_F(Security, PermissionsSignedByAnotherCaAreRejected) {
  Client forged(options(ks("forged", "alice")));
  EXPECT_FALSE(forged.connect(6.0)) << "permissions signed by another permissions CA were accepted";
  Client alice(options(ks("main", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error();
  EXPECT_EQ(server_requests(alice), 0u);
}

TEST_F(Security, ClientNotAllowedToWriteRequestsCannotMakeTheServerPlan) {
  Client watch(options(ks("main", "watch")));
  EXPECT_FALSE(watch.connect(6.0));
  auto r = watch.plan("ws-0", {0, 0}, {{1, 1}}, {});
  EXPECT_NE(r.status, S::kOk);
  Client alice(options(ks("main", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error();
  EXPECT_EQ(server_requests(alice), 0u);
}

TEST_F(Security, RevokedClientIsRejectedOthersStillServed) {
  // A keystore of its own: revocation changes the CRL that every identity of the keystore uses.
  make_keystore("revoking", "server:srv client:alice client:bob");
  make_keystore("revoking", "revoke:bob");
  ASSERT_TRUE(fs::exists(ks("revoking", "srv") / "identity_crl.pem"));
  server_.reset();
  start_server(ks("revoking", "srv"));
  // bob keeps a copy of his folder from before the revocation (with the CRL, his own participant would refuse to
  // start): the server must refuse him.
  fs::remove(ks("revoking", "bob") / "identity_crl.pem");
  Client bob(options(ks("revoking", "bob")));
  EXPECT_FALSE(bob.connect(6.0)) << "a revoked certificate was accepted";
  Client alice(options(ks("revoking", "alice")));
  ASSERT_TRUE(alice.connect(30.0)) << alice.last_error() << "\nserver log:\n" << server_->log();
  EXPECT_EQ(load_and_plan(alice), S::kOk);
}

TEST(SecurityFolder, MissingFileIsNamed) {
  char tmpl[] = "/tmp/c2g-security-folder-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  fs::path dir = tmpl;
  for (const char* f : {"identity_ca.pem", "permissions_ca.pem", "cert.pem", "governance.p7s", "permissions.p7s"})
    std::ofstream(dir / f) << "x";
  fdds::DomainParticipantQos qos;
  try {
    dds::apply_security(qos, dir.string());
    ADD_FAILURE() << "no error for a folder without key.pem";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing key.pem"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  std::ofstream(dir / "key.pem") << "x";
  dds::apply_security(qos, dir.string());
  bool has_key = false;
  for (const auto& p : qos.properties().properties())
    has_key |=
        p.name() == "dds.sec.auth.builtin.PKI-DH.private_key" && p.value() == "file://" + (dir / "key.pem").string();
  EXPECT_TRUE(has_key);
  fs::remove_all(dir);
}

TEST(SecurityFolder, FlagWinsOverEnvironment) {
  ::setenv("C2G_SECURITY_DIR", "/from/env", 1);
  EXPECT_EQ(dds::resolve_security_dir(""), "/from/env");
  EXPECT_EQ(dds::resolve_security_dir("/from/flag"), "/from/flag");
  ::unsetenv("C2G_SECURITY_DIR");
  EXPECT_EQ(dds::resolve_security_dir(""), "");
}

TEST(SecurityFolder, ServerWithAnEmptyFolderExitsNamingTheFile) {
  char tmpl[] = "/tmp/c2g-security-folder-XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  ServerProcess server({"--security", std::string(tmpl)});
  server.start();
  ASSERT_TRUE(server.running());
  EXPECT_EQ(server.wait_exit(20.0), 1);
  EXPECT_NE(server.log().find("missing identity_ca.pem"), std::string::npos) << server.log();
  fs::remove_all(tmpl);
}

}  // namespace
}  // namespace c2g::test
