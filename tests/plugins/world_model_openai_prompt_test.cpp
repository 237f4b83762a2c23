// world_model/openai's requests against a scripted local server: the replanning call, the
// prompt variants (detailed, direct) and the choice of few-shot examples.
#include "world_model_openai_support.hpp"


// --- the replanning call -----------------------------------------------------------------------

TEST(WorldModelOpenai, ReplanningSendsThePreviousProgramAndTheFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(kProgram)));
  server.push(FakeChatServer::ok(fenced(kProgram)));
  auto wm = model(server);
  lwm::WorldModelReply first = wm->propose(request());
  ASSERT_TRUE(first.ok) << first.error;
  lwm::ProgramRequest again = request();
  again.previous = &first.program;
  again.feedback = "episode 3: the end effector stalled 0.12 m short of the goal";
  lwm::WorldModelReply second = wm->propose(again);
  ASSERT_TRUE(second.ok) << second.error;
  ASSERT_EQ(server.requests(), 2u);
  const json a = json::parse(server.seen()[0].body), b = json::parse(server.seen()[1].body);
  ASSERT_EQ(b["messages"].size(), 4u);
  EXPECT_EQ(b["messages"][0], a["messages"][0]);  // the same first turn
  EXPECT_EQ(b["messages"][1], a["messages"][1]);
  EXPECT_EQ(b["messages"][2]["role"], "assistant");
  EXPECT_HAS(b["messages"][2]["content"].get<std::string>(), "```lua\n" + kProgram + "```");
  EXPECT_EQ(b["messages"][3]["role"], "user");
  EXPECT_HAS(b["messages"][3]["content"].get<std::string>(), again.feedback);
  EXPECT_NE(first.program.origin, second.program.origin);  // a different exchange
}

// --- prompt variants and few-shot examples -----------------------------------------------------

TEST(WorldModelOpenai, DetailedPromptAddsTheGeometry) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(kProgram)));
  ASSERT_TRUE(model(server, {{"prompt", "detailed"}})->propose(request()).ok);
  const std::string user = json::parse(server.seen()[0].body)["messages"][1]["content"];
  EXPECT_HAS(user, "The goal floats above the table.");
  EXPECT_HAS(user, "approach objects from above");
}

TEST(WorldModelOpenai, FewShotShowsOtherTasksProgramsNeverTheTasksOwn) {
  const fs::path programs = temp_dir("programs");
  fs::create_directories(programs / "metaworld");
  fs::create_directories(programs / "kitchen");
  std::ofstream(programs / "metaworld" / "reach.lua") << "-- OWN PROGRAM of reach\n";
  std::ofstream(programs / "metaworld" / "push.lua") << "-- program of push\n";
  std::ofstream(programs / "metaworld" / "drawer-open.lua") << "-- program of drawer-open\n";
  std::ofstream(programs / "kitchen" / "kettle.lua") << "-- program of kettle\n";
  FakeChatServer server;
  for (int i = 0; i < 4; ++i) server.push(FakeChatServer::ok(fenced(kProgram)));
  auto user_of = [&](int index) {
    return json::parse(server.seen()[index].body)["messages"][1]["content"].get<std::string>();
  };
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "2"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "2"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "0"}})->propose(request()).ok);
  const std::string two = user_of(0);
  EXPECT_EQ(two, user_of(1));  // deterministic
  EXPECT_HAS(two, "another task, metaworld/drawer-open:\n```lua\n-- program of drawer-open");
  EXPECT_HAS(two, "another task, metaworld/push:");
  EXPECT_LT(two.find("drawer-open"), two.find("push"));
  EXPECT_LACKS(two, "kettle");
  EXPECT_LACKS(two, "OWN PROGRAM");
  const std::string all = user_of(2);
  EXPECT_HAS(all, "kitchen/kettle");  // other families after the task's own
  EXPECT_LT(all.find("metaworld/push"), all.find("kitchen/kettle"));
  EXPECT_LACKS(all, "OWN PROGRAM");
  EXPECT_LACKS(user_of(3), "another task");
}

TEST(WorldModelOpenai, FewShotForADynamicVariantNeverShowsItsBaseTasksProgram) {
  // metaworld/reach-dynamic is served reach.lua by world_model/reference (docs/dynamic.md): as an
  // example it would hand the model the answer.
  const fs::path programs = temp_dir("programs-dynamic");
  fs::create_directories(programs / "metaworld");
  std::ofstream(programs / "metaworld" / "reach.lua") << "-- BASE PROGRAM of reach\n";
  std::ofstream(programs / "metaworld" / "push.lua") << "-- program of push\n";
  std::ofstream(programs / "metaworld" / "push-dynamic.lua") << "-- program of push-dynamic\n";
  FakeChatServer server;
  for (int i = 0; i < 2; ++i) server.push(FakeChatServer::ok(fenced(kProgram)));
  auto user_of = [&](int index) {
    return json::parse(server.seen()[index].body)["messages"][1]["content"].get<std::string>();
  };
  lwm::ProgramRequest dynamic = request();
  dynamic.task.name = "reach-dynamic";
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(dynamic).ok);
  const std::string shown = user_of(0);
  EXPECT_LACKS(shown, "BASE PROGRAM");
  EXPECT_LACKS(shown, "metaworld/reach:");
  EXPECT_HAS(shown, "another task, metaworld/push:\n```lua\n-- program of push");
  EXPECT_HAS(shown, "metaworld/push-dynamic:");  // another task's variant is another task
  // The base task itself still sees the variants of other tasks, and never its own program.
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(request()).ok);
  EXPECT_LACKS(user_of(1), "BASE PROGRAM");
  EXPECT_HAS(user_of(1), "metaworld/push-dynamic:");
}

TEST(WorldModelOpenai, DirectPromptWrapsAJsonWaypointListIntoAProgram) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("Here you go:\n```json\n[[[0.0, 0.6, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0],\n"
                                 " [[-0.1, 0.8, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0.5]]\n```"));
  server.push(FakeChatServer::ok("```lua\n{ {{0.0, 0.6, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0},\n"
                                 "  {{-0.05, 0.7, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0},\n"
                                 "  {{-0.1, 0.8, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 1} }\n```"));
  auto wm = model(server, {{"prompt", "direct"}});
  lwm::WorldModelReply a = wm->propose(request());
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_HAS(a.program.source, "function generate_trajectory(init_obj, goal, init_ee, init_gripper)");
  auto cs = codespace();
  lwm::CompileResult ca = cs->compile(a.program, task());
  ASSERT_TRUE(ca.ok()) << ca.feedback << "\n" << a.program.source;
  lwm::CallResult wa = ca.fn->call(state());
  ASSERT_TRUE(wa.ok) << wa.feedback;
  ASSERT_EQ(wa.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(wa.waypoints[1].ee.x(), -0.1);
  EXPECT_DOUBLE_EQ(wa.waypoints[1].gripper, 0.5);
  lwm::WorldModelReply b = wm->propose(request());
  ASSERT_TRUE(b.ok) << b.error;
  lwm::CompileResult cb = cs->compile(b.program, task());
  ASSERT_TRUE(cb.ok()) << cb.feedback;
  lwm::CallResult wb = cb.fn->call(state());
  ASSERT_TRUE(wb.ok) << wb.feedback;
  EXPECT_EQ(wb.waypoints.size(), 3u);
  // The direct prompt asks for the list, not for a program.
  const json body = json::parse(server.seen()[0].body);
  EXPECT_HAS(body["messages"][0]["content"].get<std::string>(), "Lua table literal or a JSON array");
  EXPECT_LACKS(body["messages"][1]["content"].get<std::string>(), "Write generate_trajectory");

  // Replanning in direct mode shows the list the model wrote, not the wrapper.
  server.push(FakeChatServer::ok("```lua\n{ {{0.0, 0.6, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0} }\n```"));
  lwm::ProgramRequest again = request();
  again.previous = &b.program;
  again.feedback = "waypoint 3: gripper closed too early";
  ASSERT_TRUE(wm->propose(again).ok);
  const json replan = json::parse(server.seen()[2].body);
  const std::string shown = replan["messages"][2]["content"];
  EXPECT_HAS(shown, "{-0.05, 0.7, 0.2}");
  EXPECT_LACKS(shown, "function generate_trajectory");
  EXPECT_HAS(replan["messages"][3]["content"].get<std::string>(), "Your waypoint list failed");
}

TEST(WorldModelOpenai, DirectReplyWithoutAListIsAnError) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("The robot should move to the goal."));
  lwm::WorldModelReply r = model(server, {{"prompt", "direct"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "the reply contains no waypoint list");
}
