// The Franka-Kitchen family plugin: seven tasks in one kitchen scene, one row each below (joints
// and goals, OBS_ELEMENT_INDICES / OBS_ELEMENT_GOALS, from task_ranges.hpp;
// docs/kitchen.md, "Franka Kitchen's definitions"), and kitchen/multi, several of them in one
// episode ("Multi-stage task").
#include "kitchen_task.hpp"

#include <lwm/error.hpp>
#include <lwm/plugin.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace lwm::kitchen {

namespace {

// An element's row: its joints and goals from task_ranges.hpp, and the rest.
Element element(const ElementGoals& g, std::string site, std::vector<std::string> bodies,
                std::string description, std::string geometry) {
  return {g.task, g.joints, g.goals, std::move(site), std::move(bodies), std::move(description),
          std::move(geometry)};
}

// "|<name> - <goal>|" for one joint, "|(<name> - <goal>, ...)|" for several, then
// " < <kSuccessError>": the success rule as the texts write it ("|door angle + 0.75| < 0.3").
std::string rule(const ElementGoals& g, const std::vector<std::string>& names) {
  std::string terms;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double goal = g.goals.at(i);
    if (i > 0) terms += ", ";
    terms += names[i];
    if (goal < 0.0) terms += " + " + fmt(-goal);
    if (goal > 0.0) terms += " - " + fmt(goal);
  }
  return (names.size() == 1 ? "|" + terms + "|" : "|(" + terms + ")|") + " < " + fmt(kSuccessError);
}

std::vector<Element> elements() {
  const std::string pull =
      " Pull the pin with the closed fingertips from behind: lower them onto the cabinet's top "
      "just behind the pin (3 cm from its axis, on the side away from the robot), then move ee "
      "along the circle about the hinge on which that point turns as the door opens.";
  const std::string push_fin =
      " Turn it by pushing the fin near its -x end with the closed fingertips: put ee 2.4 cm from "
      "the fin on its -y side, 3.5 cm from the axis, at z 1.68, and move ee along the circle "
      "about the knob's axis through about -1 rad.";
  const std::string microwave = fmt(kMicrowave.goals[0]);
  const std::string light = fmt(kLightSwitch.goals[0]);
  const std::string slide = fmt(kSlideCabinet.goals[0]);
  // The two burners differ in which knob (site knob_<which>_tip, body knob_<which>) and its y.
  const auto burner = [&](const ElementGoals& g, const std::string& title, const std::string& which,
                          const std::string& y) {
    const std::string angle = fmt(g.goals[0]);
    const std::string knob = "knob_" + which.substr(0, which.find('-')) + "_left";
    return element(g, knob + "_tip", {knob},
                   title + " burner: turn the " + which + " burner's knob to " + angle + " rad. obj is "
                       "the -x end of the knob's fin; goal is where that end is with the knob at " + angle +
                       " rad.",
                   "The knob is a dial on the control panel turning about the vertical axis through "
                   "(0.18, " + y + "); its fin (0.1 m long along x at rest, 1.6 cm thick, z 1.66 to 1.69) "
                   "has its -x end at obj = (0.14, " + y + ", 1.675). Negative angles turn that end towards "
                   "+y (range -1.57 to 0). Success: " + rule(g, {"knob", "flame"}) +
                       ", the flame indicator following the knob." + push_fin);
  };
  const std::string hinge = fmt(kHingeCabinet.goals[1]);
  return {
      element(kMicrowave, "microwave_pin", {"microwave_door"},
              "Microwave: open the microwave's door (a hinge on its left edge) to " + microwave +
                  " rad, swinging its free edge towards the robot. obj is a pin on top of the "
                  "door's free edge; goal is where that pin is with the door at " + microwave +
                  " rad.",
              "The microwave stands on the counter at (-0.63, 0.55), yawed by 0.3 rad; its top is "
              "z = 1.9. The door's vertical hinge is at (-0.7738, 0.338); the pin (radius 0.01 m, "
              "z 1.89 to 1.95) is 0.34 m from the hinge, at obj = (-0.449, 0.4385, 1.92) when "
              "closed, on the line from the hinge at angle 0.3 rad. Opening by a rad turns that "
              "line to 0.3 + a (a < 0). Success: " + rule(kMicrowave, {"door angle"}) + ". Grasp "
              "the pin: lower the open fingers around it (ee at the pin, 0.5 cm above obj), close "
              "them (they stop on it at a closure of about 0.7), and carry it along its circle "
              "about the hinge."),
      element(kKettle, "", {"kettle"},
              "Kettle: move the kettle from the bottom-left burner to the top-left burner. obj is "
              "the centre of the kettle's base; goal is the top-left burner.",
              "The kettle (a pot of radius 0.07 m, 0.1 m tall, with a lid and a handle on top, "
              "1 kg) stands on the stove slab (top z 1.626) at about (" + fmt(kKettleStart.x()) +
                  ", " + fmt(kKettleStart.y()) + "); goal = " + fmt(kKettleGoal) + ". Success: "
                  "the distance between obj and goal is below " + fmt(kSuccessError) + " m. It "
                  "slides on the slab (friction 0.3): push it from behind with the closed "
                  "fingertips low on the pot (ee 2.9 cm above the slab, 8.6 cm behind obj) along "
                  "the direction of the goal. Near the robot the hand above the fingertips leans "
                  "forward over what is in front of them, so come down well behind the pot (about "
                  "0.2 m behind obj) and move in low."),
      element(kLightSwitch, "light_lever_tip", {"light_lever"},
              "Light switch: flip the light switch lever on the control panel to " + light +
                  " rad, which turns the light on. obj is the lever's tip; goal is where the tip "
                  "is when flipped.",
              "The lever is 8 cm tall, hinged about the x axis at its foot (0.44, 0.40, 1.64); obj "
              "= (0.44, 0.40, 1.71) at rest. Negative angles tip its top towards +y (range -0.7 "
              "to 0). Success: " + rule(kLightSwitch, {"switch", "light"}) + ", the light "
              "following the switch. Push the lever near its top from its -y side with the closed "
              "fingertips: ee 2.5 cm from the lever at 6 cm above the foot, along the circle "
              "about the foot's axis through -0.75 rad. Come down 5 cm further from the lever "
              "and move in: the hand above the fingertips leans towards +y and would land on the "
              "lever."),
      element(kSlideCabinet, "slide_handle", {"slide_door"},
              "Slide cabinet: slide the cabinet's door to the right (+x) by " + slide + " m. obj "
                  "is the door's handle; goal is where the handle is with the door slid " + slide +
                  " m.",
              "The handle is a block 2.4 cm wide (x), 6 cm deep (y), 6 cm tall, at obj = (0.075, "
              "0.572, 1.83) with the door closed, on the door's front (y 0.602); the door slides "
              "along +x from 0 to 0.44 m. Success: " + rule(kSlideCabinet, {"slide"}) + ". Push "
              "the handle's -x face with the closed fingertips (ee 3.6 cm left of obj, same y and "
              "z) along +x."),
      burner(kBottomBurner, "Bottom", "bottom-left", "0.32"),
      burner(kTopBurner, "Top", "top-left", "0.45"),
      element(kHingeCabinet, "hinge_right_pin", {"hinge_door_right"},
              "Hinge cabinet: open the hinge cabinet's right door to " + hinge + " rad and leave "
                  "the left door closed. obj is a pin on top of the right door; goal is where that "
                  "pin is with the door at " + hinge + " rad.",
              "The cabinet stands on the counter's wing facing the robot (-x); its top is z = "
              "1.95. The right door's vertical hinge is at (0.54, -0.25); its pin (radius 0.01 m, "
              "z 1.94 to 2.0) is 0.2 m from the hinge, at obj = (0.54, -0.05, 1.97) when closed, "
              "on the line from the hinge at angle pi/2. Opening by a rad turns that line to pi/2 "
              "+ a (a > 0, towards the robot). The left door's pin is at (0.54, 0.15). Success: " +
                  rule(kHingeCabinet, {"left", "right"}) + "." + pull),
  };
}

// The multi-element task and its standard list: D4RL kitchen-mixed-v0's four elements
// (docs/kitchen.md, "Multi-stage task").
const char* const kMulti = "multi";
const char* const kStandardList = "microwave,kettle,bottom-burner,light-switch";

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

class KitchenFamily final : public TaskFamily {
 public:
  KitchenFamily(const Params& params, const HostContext& host)
      : assets_(host.assets), elements_(elements()), list_(params.str("elements")) {}

  std::vector<std::string> task_names() const override {
    std::vector<std::string> names;
    for (const Element& e : elements_) names.push_back(e.name);
    names.push_back(kMulti);
    return names;
  }

  std::unique_ptr<Task> make_task(const std::string& name) const override {
    if (name == kMulti) return std::make_unique<KitchenTask>(assets_, name, multi_elements());
    const std::vector<std::string> singles = single_names();
    if (!list_.empty() && std::find(singles.begin(), singles.end(), name) != singles.end())
      throw Error("kitchen: the option elements (\"" + list_ + "\") is for kitchen/" + kMulti +
                  "; kitchen/" + name + " is one element");
    for (const Element& e : elements_)
      if (e.name == name) return std::make_unique<KitchenTask>(assets_, e);
    throw unknown_task_error("kitchen", name, task_names());
  }

 private:
  std::vector<std::string> single_names() const {
    std::vector<std::string> names;
    for (const Element& e : elements_) names.push_back(e.name);
    return names;
  }

  /// The rows named by the option `elements` (comma-separated; empty: the standard four).
  std::vector<Element> multi_elements() const {
    const std::string text = list_.empty() ? kStandardList : list_;
    std::string known;
    for (const auto& n : single_names()) known += (known.empty() ? "" : ", ") + n;
    std::vector<Element> out;
    std::size_t at = 0;
    while (true) {
      const std::size_t comma = text.find(',', at);
      const std::string item = trim(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      if (item.empty())
        throw Error("kitchen/" + std::string(kMulti) + ": the option elements (\"" + text +
                    "\") has an empty entry; give element names separated by commas, from: " + known);
      const auto it = std::find_if(elements_.begin(), elements_.end(), [&](const Element& e) { return e.name == item; });
      if (it == elements_.end()) {
        const std::string hint = closest_name(item, single_names());
        throw Error("kitchen/" + std::string(kMulti) + ": unknown element '" + item + "' in elements (\"" +
                    text + "\")" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; known: " + known);
      }
      out.push_back(*it);
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    return out;  // KitchenTask refuses repeats
  }

  std::filesystem::path assets_;
  std::vector<Element> elements_;
  std::string list_;
};

}  // namespace

}  // namespace lwm::kitchen

LWM_PLUGIN(lwm::kitchen::KitchenFamily, "family", "kitchen", "0.1.0",
           "Franka-Kitchen tasks (microwave, kettle, light switch, slide and hinge cabinets, "
           "burners) on a Panda with 9-D joint-velocity actions; kitchen/multi does several in one "
           "episode",
           {"elements", "string", "",
            "kitchen/multi's elements, in order, comma-separated (e.g. microwave,kettle); empty: "
            "microwave,kettle,bottom-burner,light-switch"});
