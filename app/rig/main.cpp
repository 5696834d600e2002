// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-rig: HydroCast's digital twin as a DAQ device on a serial link
// (docs/acquisition.md). Creates a pseudo-terminal with a symlink at --link
// (or opens --device), runs the rig model in real time at --rate, streams
// protocol v1 frames (or serves the Modbus RTU register map of
// docs/modbus.md), obeys commands, and injects the faults asked for.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "link.hpp"
#include "modbus_slave.hpp"
#include "modbus_tcp.hpp"
#include "rig_device.hpp"

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

const char* kUsage =
    "usage: hydrocast-rig (--link PATH | --device PATH | --wire modbus-tcp --port P) [options]\n"
    "  --link PATH            create a pseudo-terminal, symlink to it at PATH\n"
    "  --device PATH          open an existing serial device or pty end instead\n"
    "  --rate HZ              sample rate (default 1000)\n"
    "  --wire line|modbus|text|modbus-tcp  line protocol v1 (default), a Modbus RTU slave (docs/modbus.md),\n"
    "                         a text stream: one line per sample, no commands (docs/text-stream.md), or\n"
    "                         the Modbus map served as Modbus TCP\n"
    "  --port P               modbus-tcp: the TCP port (0: a free one, printed), on the loopback address\n"
    "                         127.0.0.1 only: no other interface is served\n"
    "  --baud N               Modbus: the line's baud rate for frame timing (default 115200)\n"
    "  --slave-id N           Modbus: the slave address, 1..247 (default 1)\n"
    "  --log FILE             one line per frame written and per fault\n"
    "  --rig FILE             rig file (JSON); default: the paper's rig\n"
    "  --seed N               sensor noise seed (default 1)\n"
    "  --oil-temp C           oil temperature at start, and the heater's set point (default 24)\n"
    "  --epoch N              epoch at start (default 1)\n"
    "  --seconds S            exit after S seconds (default: run until SIGINT/SIGTERM)\n"
    "  --drop PCT             drop PCT %% of data frames\n"
    "  --corrupt PCT          corrupt PCT %% of data frames (bad checksum)\n"
    "  --garbage-every S      a burst of random bytes every S seconds\n"
    "  --disconnect-after S   the link goes away S seconds after start\n"
    "  --reconnect-after S    ... and comes back at the same PATH S seconds later\n"
    "  --reset-after S        device reset (new epoch, sequence restarts) after S seconds\n"
    "  --stall S              the device freezes for S seconds (at --stall-at, default 2)\n"
    "  --stall-at S           when the stall begins\n"
    "  --wrong-baud           bytes as a receiver at a mismatched baud rate sees them\n";

double now_s() {
  using clock = std::chrono::steady_clock;
  static const clock::time_point t0 = clock::now();
  return std::chrono::duration<double>(clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hydrocast;
  std::map<std::string, std::string> opt;
  const std::vector<std::string> flags = {"--wrong-baud", "--help"};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h") a = "--help";
    if (std::find(flags.begin(), flags.end(), a) != flags.end()) {
      opt[a] = "1";
      continue;
    }
    const auto eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
      opt[a.substr(0, eq)] = a.substr(eq + 1);
    } else if (a.rfind("--", 0) == 0 && i + 1 < argc) {
      opt[a] = argv[++i];
    } else {
      std::fprintf(stderr, "hydrocast-rig: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (opt.count("--help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  static const std::vector<std::string> known = {"--link",
                                                 "--port",
                                                 "--device",
                                                 "--rate",
                                                 "--wire",
                                                 "--baud",
                                                 "--slave-id",
                                                 "--log",
                                                 "--rig",
                                                 "--seed",
                                                 "--oil-temp",
                                                 "--epoch",
                                                 "--seconds",
                                                 "--drop",
                                                 "--corrupt",
                                                 "--garbage-every",
                                                 "--disconnect-after",
                                                 "--reconnect-after",
                                                 "--reset-after",
                                                 "--stall",
                                                 "--stall-at",
                                                 "--wrong-baud"};
  for (const auto& [k, v] : opt) {
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::fprintf(stderr, "hydrocast-rig: unknown option %s\n%s", k.c_str(), kUsage);
      return 2;
    }
  }
  const auto num = [&](const char* k, double def) {
    const auto it = opt.find(k);
    if (it == opt.end()) return def;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || v < 0) {
      std::fprintf(stderr, "hydrocast-rig: %s needs a non-negative number, not '%s'\n", k,
                   it->second.c_str());
      std::exit(2);
    }
    return v;
  };
  const std::string wire = opt.count("--wire") ? opt["--wire"] : "line";
  if (wire != "line" && wire != "modbus" && wire != "text" && wire != "modbus-tcp") {
    std::fprintf(stderr, "hydrocast-rig: --wire must be line, modbus, text or modbus-tcp, not '%s'\n",
                 wire.c_str());
    return 2;
  }
  const bool modbus = wire == "modbus", text = wire == "text", tcp = wire == "modbus-tcp";
  if (tcp) {
    if (!opt.count("--port") || opt.count("--link") || opt.count("--device")) {
      std::fprintf(stderr, "hydrocast-rig: --wire modbus-tcp needs --port P (and no --link or --device)\n");
      return 2;
    }
    for (const char* f : {"--drop", "--corrupt", "--garbage-every", "--disconnect-after", "--reconnect-after",
                          "--stall", "--wrong-baud"})
      if (opt.count(f)) {
        std::fprintf(stderr, "hydrocast-rig: %s is not served with --wire modbus-tcp\n", f);
        return 2;
      }
  } else if (opt.count("--link") == opt.count("--device") || opt.count("--port")) {
    std::fprintf(stderr, "hydrocast-rig: give exactly one of --link PATH and --device PATH\n%s", kUsage);
    return 2;
  }
  if (text && (opt.count("--corrupt") || opt.count("--wrong-baud"))) {
    std::fprintf(stderr,
                 "hydrocast-rig: --corrupt and --wrong-baud are not served with --wire text (no checksum)\n");
    return 2;
  }
  const double baud = num("--baud", 115200);
  const double slave_id = num("--slave-id", 1);
  if (baud < 1200 || baud > 4000000 || slave_id < 1 || slave_id > 247 || slave_id != std::floor(slave_id)) {
    std::fprintf(stderr, "hydrocast-rig: --baud must be 1200..4000000 and --slave-id 1..247\n");
    return 2;
  }
  if (modbus && opt.count("--garbage-every")) {
    std::fprintf(stderr, "hydrocast-rig: --garbage-every is not served with --wire modbus\n");
    return 2;
  }
  const auto rate = static_cast<uint32_t>(num("--rate", 1000));
  if (rate < 1 || rate > 20000) {
    std::fprintf(stderr, "hydrocast-rig: --rate must be 1..20000 Hz\n");
    return 2;
  }
  rigdev::Faults faults;
  faults.drop_pct = num("--drop", 0);
  faults.corrupt_pct = num("--corrupt", 0);
  faults.garbage_every_s = num("--garbage-every", 0);
  faults.wrong_baud = opt.count("--wrong-baud") > 0;
  const double seconds = num("--seconds", 0);
  const double disconnect_at = num("--disconnect-after", 0);
  const double reconnect_after = num("--reconnect-after", -1);
  const double reset_at = num("--reset-after", 0);
  const double stall_s = num("--stall", 0);
  const double stall_at = num("--stall-at", 2.0);

  std::FILE* log = nullptr;
  if (opt.count("--log")) {
    log = std::fopen(opt["--log"].c_str(), "w");
    if (!log) {
      std::fprintf(stderr, "hydrocast-rig: cannot write %s: %s\n", opt["--log"].c_str(),
                   std::strerror(errno));
      return 1;
    }
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);

  try {
    const rig::RigConfig cfg = opt.count("--rig") ? rig::load_rig_file(opt["--rig"]) : rig::default_rig();
    if (tcp) {
      const double port = num("--port", 0);
      if (port > 65535 || port != std::floor(port)) {
        std::fprintf(stderr, "hydrocast-rig: --port must be 0..65535\n");
        return 2;
      }
      const uint64_t seed = static_cast<uint64_t>(num("--seed", 1));
      rigdev::RigDevice dev(cfg, seed, static_cast<uint32_t>(num("--epoch", 1)), rate, faults, log,
                            rigdev::Wire::modbus, num("--oil-temp", 24.0));
      rigdev::ModbusSlave slave(dev, static_cast<uint8_t>(slave_id), static_cast<uint32_t>(baud), faults, log,
                                seed);
      rigdev::TcpServer server(static_cast<uint16_t>(port));
      std::fprintf(stderr, "hydrocast-rig: Modbus TCP unit %d on 127.0.0.1:%u, %u Hz\n",
                   static_cast<int>(slave_id), static_cast<unsigned>(server.port()), rate);
      const double t0 = now_s();
      bool reset_done = false;
      double next_flush = 0;
      while (!g_stop) {
        const double t = now_s() - t0;
        if (seconds > 0 && t >= seconds) break;
        if (reset_at > 0 && !reset_done && t >= reset_at) {
          reset_done = true;
          dev.reset("reset button");
        }
        server.io(500, [&](uint8_t unit, std::string_view pdu) {
          return slave.serve_tcp(unit, pdu, now_s() - t0);
        });
        dev.advance(now_s() - t0, server.connected());
        if (log && t >= next_flush) {
          std::fflush(log);
          next_flush = t + 0.1;
        }
      }
      std::fprintf(stderr, "hydrocast-rig: %llu requests answered, %llu samples taken\n",
                   static_cast<unsigned long long>(slave.answered()),
                   static_cast<unsigned long long>(dev.samples_taken()));
      if (log) std::fclose(log);
      return 0;
    }
    const bool is_pty = opt.count("--link") > 0;
    const std::string path = is_pty ? opt["--link"] : opt["--device"];
    const auto open_link = [&] {
      return is_pty ? rigdev::Link::create_pty(path) : rigdev::Link::open_device(path);
    };
    rigdev::Link link = open_link();
    std::fprintf(stderr, "hydrocast-rig: %s -> %s, %u Hz\n", path.c_str(), link.name().c_str(), rate);
    const uint64_t seed = static_cast<uint64_t>(num("--seed", 1));
    rigdev::RigDevice dev(cfg, seed, static_cast<uint32_t>(num("--epoch", 1)), rate, faults, log,
                          modbus ? rigdev::Wire::modbus
                          : text ? rigdev::Wire::text
                                 : rigdev::Wire::line,
                          num("--oil-temp", 24.0));
    rigdev::ModbusSlave slave(dev, static_cast<uint8_t>(slave_id), static_cast<uint32_t>(baud), faults, log,
                              seed);
    if (modbus)
      std::fprintf(stderr, "hydrocast-rig: Modbus RTU slave %d at %.0f baud\n", static_cast<int>(slave_id),
                   baud);
    const double t0 = now_s();
    bool disconnected = false, disconnect_done = false, reset_done = false, stall_done = false;
    double reconnect_at = -1;
    double next_flush = 0;
    char buf[4096];
    while (!g_stop) {
      const double t = now_s() - t0;
      if (seconds > 0 && t >= seconds) break;
      // ---- scheduled faults
      if (disconnect_at > 0 && !disconnect_done && t >= disconnect_at) {
        disconnect_done = true;
        disconnected = true;
        dev.log_event("disconnect");
        dev.discard_pending();
        slave.discard_pending();
        link.close();
        if (reconnect_after >= 0) reconnect_at = t + reconnect_after;
      }
      if (disconnected && reconnect_at >= 0 && t >= reconnect_at) {
        link = open_link();
        disconnected = false;
        reconnect_at = -1;
        dev.log_event("reconnect");
        std::fprintf(stderr, "hydrocast-rig: link back at %s -> %s\n", path.c_str(), link.name().c_str());
      }
      if (reset_at > 0 && !reset_done && t >= reset_at) {
        reset_done = true;
        dev.reset("reset button");
      }
      if (stall_s > 0 && !stall_done && t >= stall_at) {
        stall_done = true;
        dev.log_event("stall");
        const double until = now_s() + stall_s;
        while (!g_stop && now_s() < until) ::usleep(10000);
      }
      // ---- link I/O and the model
      const bool present = !disconnected && link.peer_present();
      if (modbus) {
        // wake for the end of a request (3.5 characters of silence) or an answer due
        const double d = slave.next_deadline(now_s() - t0);
        const int wait_us = d < 0 ? 500 : std::clamp(static_cast<int>(d * 1e6), 20, 500);
        const std::size_t n = link.read(buf, sizeof buf, wait_us);
        if (n > 0) slave.receive(buf, n, now_s() - t0);
        dev.advance(now_s() - t0, present);
        slave.poll(now_s() - t0);
        if (present) {
          while (slave.pending_size() > 0) {
            const std::size_t w = link.write(slave.pending_data(), slave.pending_size());
            if (w == 0) break;
            slave.consumed(w);
          }
        } else {
          slave.discard_pending();
        }
        if (log && t >= next_flush) {
          std::fflush(log);
          next_flush = t + 0.1;
        }
        continue;
      }
      const std::size_t n = link.read(buf, sizeof buf, 500);
      if (n > 0) dev.receive(buf, n, now_s() - t0);
      dev.advance(now_s() - t0, present);
      if (present) {
        while (dev.pending_size() > 0) {
          const std::size_t w = link.write(dev.pending_data(), dev.pending_size());
          if (w == 0) break;
          dev.consumed(w);
        }
      } else if (!disconnected) {
        // nobody on the pty: what is queued cannot reach a host that is not there
        dev.discard_pending();
      }
      if (log && t >= next_flush) {
        std::fflush(log);
        next_flush = t + 0.1;
      }
    }
    if (modbus) {
      std::fprintf(stderr, "hydrocast-rig: %llu requests answered, %llu samples taken\n",
                   static_cast<unsigned long long>(slave.answered()),
                   static_cast<unsigned long long>(dev.samples_taken()));
    } else {
      std::fprintf(stderr, "hydrocast-rig: %llu frames written\n",
                   static_cast<unsigned long long>(dev.frames_logged()));
    }
    link.close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrocast-rig: %s\n", e.what());
    if (log) std::fclose(log);
    return 1;
  }
  if (log) std::fclose(log);
  return 0;
}
