#pragma once
// A minimal world model for the host tests: returns a fixed program that names the plugin.
#include <lwm/stage.hpp>

#include <string>

class TestWorldModel : public lwm::WorldModel {
 public:
  explicit TestWorldModel(std::string name) : name_(std::move(name)) {}
  std::string label() const override { return "test:" + name_; }
  lwm::WorldModelReply propose(const lwm::ProgramRequest&) override {
    lwm::WorldModelReply r;
    r.ok = true;
    r.program.source = "-- from " + name_;
    r.program.origin = "test:" + name_;
    return r;
  }

 private:
  std::string name_;
};
