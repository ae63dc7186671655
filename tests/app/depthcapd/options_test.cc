#include <filesystem>

#include <catch2/catch.hpp>

#include "app/depthcapd/options.h"
#include "app/depthcapd/pipeline_settings.h"
#include "app/depthcapd/wiring.h"

using namespace depthcap;
using namespace depthcap::daemon;

TEST_CASE("command line: shortcuts, repeats, and errors that name the argument", "[daemon][options]") {
  Result<CommandLine> line = ParseCommandLine(
      {"--camera", "/x.oni", "--database=/m.db", "--target", "osceleton@127.0.0.1:7110", "--target", "127.0.0.1:9000",
       "--set", "a.b=1", "--set", "c.d=2", "--frames", "30", "--deterministic", "--stats"});
  REQUIRE(line.ok());
  CHECK(line->overrides == std::vector<std::string>{"a.b=1", "c.d=2"});
  ServiceSettings s;
  REQUIRE(s.config.targets.size() == 1);  // the config's default target, replaced below
  line->overrides.clear();
  REQUIRE(ApplyConfigOptions(*line, &s.config).ok());
  REQUIRE(ApplyCommandLine(*line, &s).ok());
  CHECK(s.config.camera_uri == "/x.oni");
  CHECK(s.config.database_path == "/m.db");
  REQUIRE(s.config.targets.size() == 2);
  CHECK(s.config.targets[0].profile == "osceleton");
  CHECK(s.config.targets[0].port == 7110);
  CHECK(s.config.targets[1].profile == "depthcap");
  CHECK(s.config.targets[1].host == "127.0.0.1");
  CHECK(s.max_frames == 30);
  CHECK(s.deterministic);
  CHECK(s.stats);
  CHECK_FALSE(s.config.camera_realtime);
  CHECK(ParseCommandLine({"--frames", "x"}).status().message().find("--frames") != std::string::npos);
  CHECK(ParseCommandLine({"--camera"}).status().message().find("needs a value") != std::string::npos);
  CHECK(ParseCommandLine({"--bogus"}).status().message().find("'--bogus'") != std::string::npos);
  CHECK(ParseCommandLine({"--check-config", "f.toml"})->action == CommandLine::Action::kCheckConfig);
  CHECK_FALSE(ParseTargetShortcut("osceleton@127.0.0.1").ok());
  CHECK_FALSE(ParseTargetShortcut("@127.0.0.1:9").ok());
  CHECK_FALSE(ParseTargetShortcut("h:70000").ok());
}

TEST_CASE("matching settings become pipeline and model options", "[daemon][options]") {
  ServiceSettings s;
  s.config.window = 12;
  s.config.shortlist = 4;
  s.config.max_cost = 0.5;
  s.config.features = "depth";
  const PipelineOptions p = PipelineOptionsFrom(s);
  CHECK(p.matcher.window == 12);
  CHECK(p.matcher.shortlist.max_motions == 4);
  CHECK(p.matcher.max_cost_per_frame == 16384ull * 16384ull);
  CHECK(p.skeleton.right_handed);
  CHECK(p.background.learn_frames == 0);
  s.config.learn_room_frames = 30;
  CHECK(PipelineOptionsFrom(s).background.learn_frames == 30);
  s.config.right_handed = false;
  CHECK_FALSE(PipelineOptionsFrom(s).skeleton.right_handed);
  CHECK(ModelOptionsFrom(s)->features.set == FeatureSet::kSkeleton);
  CHECK(ModelOptionsFrom(s)->features.projection_weight == 0);
  s.config.features = "body";
  CHECK(ModelOptionsFrom(s)->features.weight == MatchingFeatureSpec().weight);
  CHECK(ModelOptionsFrom(s)->features.projection_weight == kMatchingProjectionWeight);
  for (const char* other : {"paper", "both", "both_signs", "shape", "depth", "skeleton"}) {
    INFO(other);
    s.config.features = other;
    CHECK(ModelOptionsFrom(s)->features.projection_weight == 0);
  }
  s.config.features = "colour";
  CHECK_FALSE(ModelOptionsFrom(s).ok());
}

TEST_CASE("Overrides apply to the --target targets, after the shortcuts", "[daemon][options]") {
  // As main.cc and the SIGHUP reload read them: LoadSettings, then ApplyCommandLine.
  Result<CommandLine> line =
      ParseCommandLine({"--config", "/nonexistent/depthcap.toml", "--target", "osceleton@127.0.0.1:7110", "--set",
                        "target.0.units=normalised", "--camera", "/x.oni", "--set", "camera.uri=/y.oni"});
  REQUIRE(line.ok());
  line->config_given = false;  // the absent file gives the built-in defaults
  Result<ServiceSettings> s = LoadSettings(*line);
  REQUIRE(s.ok());
  REQUIRE(ApplyCommandLine(*line, &*s).ok());
  REQUIRE(s->config.targets.size() == 1);
  CHECK(s->config.targets[0].profile == "osceleton");
  CHECK(s->config.targets[0].units == "normalised");
  CHECK(s->config.camera_uri == "/y.oni");  // --set comes after --camera

  // An override naming a target that the --target list does not have is refused.
  line->overrides = {"target.osceleton.units=mm"};
  const Result<ServiceSettings> unnamed = LoadSettings(*line);
  CHECK(unnamed.status().message().find("there is no target named 'osceleton'") != std::string::npos);
  line->overrides = {"target.2.units=mm"};
  CHECK(LoadSettings(*line).status().message().find("there is no target 2") != std::string::npos);

  // --deterministic would overrule these overrides: refused rather than ignored.
  Result<CommandLine> stepped = ParseCommandLine({"--deterministic", "--set", "camera.realtime=true"});
  REQUIRE(stepped.ok());
  ServiceSettings settings;
  const Status refused = ApplyCommandLine(*stepped, &settings);
  CHECK(refused.message().find("--deterministic") != std::string::npos);
  CHECK(refused.message().find("camera.realtime") != std::string::npos);

  // A bad --target is a usage error, found with the command line.
  CHECK(ParseCommandLine({"--target", "osceleton@nowhere"}).status().message().find("--target") != std::string::npos);
}

TEST_CASE("command line: the check takes its file, the --config file or the default", "[daemon][options]") {
  const auto check = [](std::vector<std::string> args) {
    Result<CommandLine> line = ParseCommandLine(args);
    REQUIRE(line.ok());
    CHECK(line->action == CommandLine::Action::kCheckConfig);
    return *line;
  };
  CHECK(check({"--check-config", "f.toml"}).config_path == "f.toml");
  CHECK(check({"--check-config=f.toml"}).config_path == "f.toml");
  CHECK(check({"--check-config", "--config", "f.toml"}).config_path == "f.toml");
  CHECK(check({"--config", "f.toml", "--check-config"}).config_path == "f.toml");
  CHECK(check({"--check-config", "f.toml", "--config", "f.toml"}).config_given);
  const CommandLine alone = check({"--check-config"});
  CHECK(alone.config_path == kDefaultConfigPath);
  CHECK_FALSE(alone.config_given);
  CHECK(check({"--check-config", "--set", "matching.window=4"}).overrides.size() == 1);
  const Status two = ParseCommandLine({"--check-config", "a.toml", "--config", "b.toml"}).status();
  CHECK(two.message().find("name two files") != std::string::npos);
  CHECK_FALSE(ParseCommandLine({"--check-config="}).ok());
}

TEST_CASE("a malformed virtual-camera URI is refused, a missing file waited for", "[daemon][options]") {
  for (const char* uri : {"depthcap-virtual://nosuchsource", "depthcap-virtual://synthetic?bogus=1",
                          "depthcap-virtual://synthetic?motion=nosuch", "depthcap-virtual://synthetic?distance=abc",
                          "depthcap-virtual://bvh"}) {
    INFO(uri);
    ServiceSettings s;
    s.config.camera_uri = uri;
    const Status refused = CheckSettings(s);
    CHECK(refused.code() == StatusCode::kInvalidArgument);
    CHECK(refused.message().find(std::string("camera.uri: ") + uri + ": ") == 0);
  }
  ServiceSettings s;
  s.config.camera_uri = "depthcap-virtual://synthetic?motion=hihg_wave";
  CHECK(CheckSettings(s).message().find("did you mean 'high_wave'?") != std::string::npos);
  for (const char* uri : {"", "depthcap-virtual://synthetic?motion=high-wave", "depthcap-virtual://bvh?file=/no/x.bvh",
                          "/no/such.oni", "freenect://0"}) {
    INFO(uri);
    s.config.camera_uri = uri;
    CHECK(CheckSettings(s).ok());
  }
}

TEST_CASE("the --camera shortcut takes camera.uri's checks", "[daemon][options]") {
  Result<CommandLine> line = ParseCommandLine({"--camera", "/" + std::string(251, 'x') + ".oni"});
  REQUIRE(line.ok());
  DaemonConfig c;
  const Status refused = ApplyConfigOptions(*line, &c);
  CHECK(refused.message() == "--camera: camera.uri must be at most 255 bytes long, not 256");
  CHECK(c.camera_uri.empty());
  line->camera = "x.oni";
  CHECK(ApplyConfigOptions(*line, &c).message().find("--camera: camera.uri must name an .oni file by its absolute") ==
        0);
}

TEST_CASE("command line: usage errors say what is wrong", "[daemon][options]") {
  const auto refused = [](std::vector<std::string> args, const std::string& fragment) {
    const Status s = ParseCommandLine(args).status();
    INFO(args.front() << " " << args.back() << " -> " << s.message());
    CHECK(s.code() == StatusCode::kInvalidArgument);
    CHECK(s.message().find(fragment) != std::string::npos);
  };
  refused({"--set", "matching.window"}, "--set: override 'matching.window': expected section.key=value");
  refused({"--set", "=3"}, "--set: override '=3': expected section.key=value");
  refused({"--target", "osc@127.0.0.1:9000"}, "unknown OSC profile 'osc'");
  refused({"--frames", "0"}, "--frames: at least 1, not 0; leave it out to run until stopped");
  refused({"--target", "depthcap@127.0.0.1:0"}, "the port must be between 1 and 65535, not 0");
  refused({"--target", "depthcap@127.0.0.1:65536"}, "the port must be between 1 and 65535, not 65536");
  refused({"--target", "depthcap@127.0.0.1:9000", "--target", "127.0.0.1:9000"},
          "depthcap@127.0.0.1:9000 is given twice");
  refused({"--frame", "3"}, "unknown argument '--frame' (did you mean '--frames'?)");
  refused({"--runtime_dir=/x"}, "(did you mean '--runtime-dir'?)");
  CHECK(ParseCommandLine({"--set", "matching.window=0"}).ok());  // the value: checked with the config
  CHECK(ParseCommandLine({"--target", "depthcap@127.0.0.1:9000", "--target", "depthcap@127.0.0.1:9001"}).ok());
}

TEST_CASE("command line: relative shortcut paths are taken from the working directory", "[daemon][options]") {
  const std::string cwd = std::filesystem::current_path().string();
  Result<CommandLine> line =
      ParseCommandLine({"--database", "demo.db", "--runtime-dir", "./relrun", "--camera", "rec/x.oni"});
  REQUIRE(line.ok());
  CHECK(*line->database == cwd + "/demo.db");
  CHECK(*line->runtime_dir == cwd + "/relrun");
  CHECK(*line->camera == cwd + "/rec/x.oni");
  DaemonConfig c;
  REQUIRE(ApplyConfigOptions(*line, &c).ok());
  CHECK(c.database_path == cwd + "/demo.db");
  for (const char* uri : {"freenect://0", "1d27/0600@2/3", "depthcap-virtual://synthetic", "/abs/x.oni"}) {
    CHECK(*ParseCommandLine({"--camera", uri})->camera == uri);  // not a relative .oni path: as given
  }
  line = ParseCommandLine({"--runtime-dir", ""});
  REQUIRE(line.ok());
  CHECK(ApplyConfigOptions(*line, &c).message() == "--runtime-dir: database.runtime_dir must not be empty");
  line = ParseCommandLine({"--database="});
  REQUIRE(line.ok());
  CHECK(ApplyConfigOptions(*line, &c).message() == "--database: database.path must not be empty");
}
