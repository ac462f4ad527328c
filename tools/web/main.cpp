// klopfdog web: people train the simulated dog from a web page. Serves the paper's
// study online: an invite link per participant, the experimenter's page, and each
// session's dog live in the browser (docs/web.md).
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli.hpp"
#include "invite_book.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "web_server.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog web [--port P] [--bind ADDR] [--out DIR] [--max-sessions N] [--dog PREFIX]\n"
    "                    [--lcm-url URL]\n"
    "  Runs the study online. Prints the address it listens on and the experimenter's link,\n"
    "  whose page makes an invite link per participant.\n"
    "  --port: default 8080; 0 takes a free port.  --bind: default 127.0.0.1 (this machine only).\n"
    "  --out: where invites and session logs are kept (default web-study); they survive a restart.\n"
    "  --max-sessions: participants at once (default 8).  --dog: session N's LCM channels are under\n"
    "  the dog name PREFIX<N> (default web).  --lcm-url: where they are published (default LCM's,\n"
    "  with ttl=0; 'none' publishes nothing).\n";

std::string sibling(const char* name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

web::ServerOptions read_options(cli::Arguments& args, std::string& out) {
  web::ServerOptions o;
  o.bind = args.option("bind", "127.0.0.1");
  const int port = std::stoi(args.option("port", "8080"));
  if (port < 0 || port > 65535) throw cli::UsageError("--port must be 0..65535");
  o.port = static_cast<std::uint16_t>(port);
  o.max_sessions = std::stoi(args.option("max-sessions", "8"));
  if (o.max_sessions < 1 || o.max_sessions > 64) throw cli::UsageError("--max-sessions must be 1..64");
  o.dog_prefix = args.option("dog", "web");
  if (!bridge::valid_dog_name(o.dog_prefix + "64"))
    throw cli::UsageError("--dog must be letters, digits, _ or - (at most 30)");
  o.lcm_url = args.option("lcm-url", "udpm://239.255.76.67:7667?ttl=0");
  if (o.lcm_url == "none") o.lcm_url.clear();
  out = args.option("out", "web-study");
  o.study_sets_path = std::string(KLOPFDOG_CONFIG_DIR) + "/study-sets.yaml";
  o.study_report_binary = sibling("klopfdog-study-report");
  args.positional();
  return o;
}

}  // namespace

// Reading the options, the invites and binding the port are the input; serving is the job.
int main(int argc, char** argv) {
  return cli::run_command("klopfdog web", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    std::string out;
    const auto options = read_options(args, out);
    auto invites = std::make_shared<web::InviteBook>(out);
    auto server = std::make_shared<web::WebServer>(options, *invites);
    return [invites, server, options] {
      const std::string base = "http://" + options.bind + ":" + std::to_string(server->port()) + "/";
      std::printf("klopfdog web: listening on %s\n", base.c_str());
      std::printf("klopfdog web: experimenter: %sexperimenter?k=%s\n", base.c_str(),
                  invites->experimenter_token().c_str());
      std::fflush(stdout);
      server->run();
      std::printf("klopfdog web: stopped; every session's log is closed\n");
      return cli::kExitOk;
    };
  });
}
