#pragma once
// A packet capture on the loopback interface (an AF_PACKET raw socket, so it needs CAP_NET_RAW): counts the UDP
// payload bytes sent to the ports of one DDS domain and says whether a byte string appeared in any of them.
#include <arpa/inet.h>
#include <linux/filter.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace c2g::test {

class LoopbackCapture {
 public:
  LoopbackCapture(int domain, std::vector<uint8_t> needle) : domain_(domain), needle_(std::move(needle)) {}
  ~LoopbackCapture() { stop(); }

  // False with the reason when the socket cannot be opened (no CAP_NET_RAW) or bound.
  bool start(std::string* why) {
    fd_ = ::socket(AF_PACKET, SOCK_RAW | SOCK_CLOEXEC, htons(ETH_P_ALL));
    if (fd_ < 0) {
      *why = std::string("cannot open a raw socket (needs CAP_NET_RAW): ") + std::strerror(errno);
      return false;
    }
    // Only the domain's UDP reaches the socket (filtered in the kernel), so the traffic of tests running beside
    // this one cannot fill its buffer: a dropped packet could have held the needle, so drops fail the capture.
    const unsigned lo_port = 7400u + 250u * static_cast<unsigned>(domain_), hi_port = lo_port + 249u;
    sock_filter code[] = {
        {BPF_LD | BPF_H | BPF_ABS, 0, 0, 12},        // ethertype
        {BPF_JMP | BPF_JEQ | BPF_K, 0, 7, 0x0800},   // IPv4, else drop
        {BPF_LD | BPF_B | BPF_ABS, 0, 0, 23},        // IP protocol
        {BPF_JMP | BPF_JEQ | BPF_K, 0, 5, 17},       // UDP, else drop
        {BPF_LDX | BPF_B | BPF_MSH, 0, 0, 14},       // X = IP header length
        {BPF_LD | BPF_H | BPF_IND, 0, 0, 14 + 2},    // UDP destination port
        {BPF_JMP | BPF_JGE | BPF_K, 0, 2, lo_port},  // below the domain: drop
        {BPF_JMP | BPF_JGT | BPF_K, 1, 0, hi_port},  // above the domain: drop
        {BPF_RET | BPF_K, 0, 0, 0x40000},            // keep the whole packet
        {BPF_RET | BPF_K, 0, 0, 0},                  // drop
    };
    sock_fprog prog{static_cast<unsigned short>(sizeof code / sizeof code[0]), code};
    if (::setsockopt(fd_, SOL_SOCKET, SO_ATTACH_FILTER, &prog, sizeof prog) != 0) {
      *why = std::string("cannot attach the packet filter: ") + std::strerror(errno);
      return false;
    }
    int one = 1;  // loopback shows each packet twice; the copy sent is not needed (Linux >= 4.20; else skipped below)
    ::setsockopt(fd_, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one);
    int buf = 32 << 20;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &buf, sizeof buf);  // without CAP_NET_ADMIN: rmem_max
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
    timeval tv{0, 100 * 1000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_ALL);
    addr.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    if (addr.sll_ifindex == 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      *why = std::string("cannot bind to lo: ") + std::strerror(errno);
      return false;
    }
    thread_ = std::thread([this] { run(); });
    return true;
  }

  void stop() {
    if (thread_.joinable()) {
      stop_ = true;
      thread_.join();
    }
    if (fd_ >= 0) {
      tpacket_stats st{};
      socklen_t len = sizeof st;
      if (::getsockopt(fd_, SOL_PACKET, PACKET_STATISTICS, &st, &len) == 0) drops_ += st.tp_drops;
      ::close(fd_);
      fd_ = -1;
    }
  }

  bool saw_needle() const { return found_.load(); }
  uint64_t domain_udp_bytes() const { return bytes_.load(); }
  uint64_t drops() const { return drops_; }  // packets the kernel dropped for this socket (valid after stop())

 private:
  void run() {
    std::vector<uint8_t> pkt(1 << 17);
    // RTPS ports of a domain: 7400 + 250 * domain + offsets below 250 (DDS-RTPS 9.6.1.1).
    const unsigned lo_port = 7400u + 250u * static_cast<unsigned>(domain_), hi_port = lo_port + 249u;
    while (!stop_) {
      sockaddr_ll from{};
      socklen_t flen = sizeof from;
      ssize_t n = ::recvfrom(fd_, pkt.data(), pkt.size(), 0, reinterpret_cast<sockaddr*>(&from), &flen);
      if (n <= 0) continue;
      if (from.sll_pkttype == PACKET_OUTGOING) continue;  // loopback shows each packet twice
      const auto len = static_cast<std::size_t>(n);
      if (len < 14 + 20 + 8 || pkt[12] != 0x08 || pkt[13] != 0x00) continue;  // Ethernet + IPv4 only
      const std::size_t ip = 14, ihl = (pkt[ip] & 0x0fu) * 4u;
      if (pkt[ip + 9] != 17 || len < ip + ihl + 8) continue;  // UDP
      const std::size_t udp = ip + ihl;
      const unsigned dport = (static_cast<unsigned>(pkt[udp + 2]) << 8) | pkt[udp + 3];
      if (dport < lo_port || dport > hi_port) continue;
      const auto* begin = pkt.data() + udp + 8;
      const auto* end = pkt.data() + len;
      bytes_ += static_cast<uint64_t>(end - begin);
      if (std::search(begin, end, needle_.begin(), needle_.end()) != end) found_ = true;
    }
  }

  int domain_;
  std::vector<uint8_t> needle_;
  int fd_ = -1;
  std::thread thread_;
  std::atomic<bool> stop_{false}, found_{false};
  std::atomic<uint64_t> bytes_{0};
  uint64_t drops_ = 0;
};

}  // namespace c2g::test
