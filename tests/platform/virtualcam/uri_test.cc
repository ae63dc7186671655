// The virtual camera's URI scheme (no OpenNI2 needed).
#include <catch2/catch.hpp>

#include "platform/virtualcam/uri.h"

namespace depthcap::virtualcam {
namespace {

TEST_CASE("defaults: the synthetic performer, looping, 320x240") {
  Result<VirtualCameraSpec> spec = ParseVirtualCameraUri(kDefaultUri);
  REQUIRE(spec.ok());
  CHECK(spec->kind == SourceKind::kSynthetic);
  CHECK(spec->motion == "high_wave");
  CHECK(spec->loop);
  CHECK(spec->width == 320);
  CHECK(spec->fps == 0);
}

TEST_CASE("options are read, dashes in motion names become underscores, paths are percent-decoded") {
  Result<VirtualCameraSpec> s =
      ParseVirtualCameraUri("depthcap-virtual://synthetic?motion=front-kick&height=1600&seed=7&res=640x480&loop=0");
  REQUIRE(s.ok());
  CHECK(s->motion == "front_kick");
  CHECK(s->performer_height_mm == 1600);
  CHECK(s->seed == 7);
  CHECK(s->width == 640);
  CHECK(s->height == 480);
  CHECK_FALSE(s->loop);
  Result<VirtualCameraSpec> m = ParseVirtualCameraUri("depthcap-virtual://msr?file=/data/a%26b%20c.mat&fps=10");
  REQUIRE(m.ok());
  CHECK(m->kind == SourceKind::kMsr);
  CHECK(m->path == "/data/a&b c.mat");
  CHECK(m->fps == 10);
  Result<VirtualCameraSpec> b = ParseVirtualCameraUri("depthcap-virtual://bvh?file=x.bvh");
  REQUIRE(b.ok());
  CHECK(b->performer_height_mm == 0);  // as captured
}

TEST_CASE("bad URIs are rejected with the offending part named") {
  const auto error = [](const std::string& uri) {
    Result<VirtualCameraSpec> s = ParseVirtualCameraUri(uri);
    REQUIRE_FALSE(s.ok());
    CHECK(s.status().code() == StatusCode::kInvalidArgument);
    return s.status().message();
  };
  CHECK_THAT(error("file:///x.mat"), Catch::Contains("not a depthcap-virtual://"));
  CHECK_THAT(error("depthcap-virtual://msr"), Catch::Contains("missing file=PATH"));
  CHECK_THAT(error("depthcap-virtual://raw?file=/x"), Catch::Contains("unknown option 'file'"));
  CHECK_THAT(error("depthcap-virtual://synthetic?height=tall"), Catch::Contains("height=tall"));
  CHECK_THAT(error("depthcap-virtual://synthetic?loop=2"), Catch::Contains("loop"));
  CHECK_THAT(error("depthcap-virtual://synthetic?res=100x100"), Catch::Contains("320x240 or 640x480"));
  CHECK_THAT(error("depthcap-virtual://msr?file=%zz"), Catch::Contains("percent escape"));
  CHECK_THAT(error("depthcap-virtual://synthetic?seed"), Catch::Contains("not key=value"));
}

TEST_CASE("people= and scene= choose a scene of several performers") {
  Result<VirtualCameraSpec> plain = ParseVirtualCameraUri(kDefaultUri);
  REQUIRE(plain.ok());
  CHECK(plain->people == 1);
  CHECK(plain->scene.empty());
  Result<VirtualCameraSpec> s = ParseVirtualCameraUri("depthcap-virtual://synthetic?people=3&scene=passing");
  REQUIRE(s.ok());
  CHECK(s->people == 3);
  CHECK(s->scene == "passing");
  Result<VirtualCameraSpec> four = ParseVirtualCameraUri("depthcap-virtual://synthetic?people=4");
  REQUIRE(four.ok());
  CHECK(four->people == 4);
  CHECK(four->scene.empty());  // the default for four: mixed
}

TEST_CASE("bad people= and scene= values are refused naming the URI and the key") {
  const auto error = [](const std::string& uri) {
    Result<VirtualCameraSpec> s = ParseVirtualCameraUri(uri);
    REQUIRE_FALSE(s.ok());
    CHECK(s.status().code() == StatusCode::kInvalidArgument);
    CHECK_THAT(s.status().message(), Catch::Contains(uri));
    return s.status().message();
  };
  CHECK_THAT(error("depthcap-virtual://synthetic?people=0"), Catch::Contains("people=0"));
  CHECK_THAT(error("depthcap-virtual://synthetic?people=5"), Catch::Contains("people=5"));
  CHECK_THAT(error("depthcap-virtual://synthetic?people=2.5"), Catch::Contains("whole number"));
  CHECK_THAT(error("depthcap-virtual://synthetic?people=two"), Catch::Contains("people=two"));
  CHECK_THAT(error("depthcap-virtual://synthetic?people=2&scene=queue"), Catch::Contains("scene=queue"));
  CHECK_THAT(error("depthcap-virtual://synthetic?scene=crossing"), Catch::Contains("at least 2"));
  CHECK_THAT(error("depthcap-virtual://synthetic?people=2&scene=mixed"), Catch::Contains("at least 3"));
  CHECK_THAT(error("depthcap-virtual://synthetic?scene="), Catch::Contains("scene name"));
  CHECK_THAT(error("depthcap-virtual://bvh?file=x.bvh&people=2"), Catch::Contains("unknown option 'people'"));
  CHECK_THAT(error("depthcap-virtual://synthetic?empty=61"), Catch::Contains("empty"));
  CHECK_THAT(error("depthcap-virtual://msr?file=x.mat&empty=1"), Catch::Contains("unknown option 'empty'"));
  Result<VirtualCameraSpec> empty = ParseVirtualCameraUri("depthcap-virtual://synthetic?people=2&empty=1.5");
  REQUIRE(empty.ok());
  CHECK(empty->empty_s == 1.5);
}

}  // namespace
}  // namespace depthcap::virtualcam
