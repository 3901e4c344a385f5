// The plugin host's child on its own, against a fake child (fake_child.py)
// that speaks the wire well or breaks it one way at a time: replies in
// fragments, a refused or oversized or hung handshake, a child that hangs,
// dies, half-replies or closes its pipe and lives on. Each is an outcome,
// never an answer made of stray bytes, and a broken child is always gone.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <chrono>

#include "../../src/plugin_host/child.h"

namespace polyaudit::testing {
namespace {

using plugin_wire::Child;
using plugin_wire::Reply;

const std::string kFake = POLYAUDIT_SOURCE_DIR "/tests/plugin_host/fake_child.py";

Case triangle(double first) {
  Case c;
  c.kind = Kind::point_in_triangle;
  c.polygon2 = {{first, 2}, {3, 4}, {5, 6}};
  c.query2 = {7, 8};
  return c;
}

/// A started fake child in `mode`.
void start(Child& child, const std::string& mode) {
  std::string message, err;
  BOOST_REQUIRE_MESSAGE(child.start(kFake, {mode}, "", 10000, &message, &err), err);
  BOOST_TEST(message == "ready");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(plugin_host)

BOOST_AUTO_TEST_CASE(replies_in_fragments_are_put_together_in_order) {
  Child child;
  start(child, "fragments");
  Reply r{};
  BOOST_TEST((child.ask(triangle(1), 10000, &r) == Outcome::answered));
  BOOST_TEST(r.ret == 3);  // the fake echoes the vertex count and the first three doubles
  BOOST_TEST(r.values[0] == 1.0);
  BOOST_TEST(r.values[1] == 2.0);
  BOOST_TEST(r.values[2] == 3.0);
  std::vector<Case> cases;
  cases.reserve(40);
  for (int i = 0; i < 40; ++i) cases.push_back(triangle(i + 0.5));
  std::vector<Reply> replies;
  const auto far = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  const std::vector<Outcome> out = child.ask_batch(cases, 10000, far, &replies);
  BOOST_REQUIRE(out.size() == cases.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    BOOST_TEST((out[i] == Outcome::answered));
    BOOST_TEST(replies[i].values[0] == double(i) + 0.5);
  }
}

BOOST_AUTO_TEST_CASE(a_reply_to_another_request_breaks_the_protocol) {
  // The first request gets two replies: the second carries its sequence number, not the next one's
  Child child;
  start(child, "extra-reply-on-first");
  Reply r{};
  BOOST_TEST((child.ask(triangle(1), 10000, &r) == Outcome::answered));
  BOOST_TEST(!child.broke_protocol());
  BOOST_TEST((child.ask(triangle(2), 10000, &r) == Outcome::crashed));
  BOOST_TEST(child.broke_protocol());
  BOOST_TEST(!child.running());  // stopped: none of its later bytes is believed
}

BOOST_AUTO_TEST_CASE(a_broken_handshake_fails_the_start_with_the_reason) {
  std::string message, err;
  Child refused;
  BOOST_TEST(!refused.start(kFake, {"handshake-error"}, "", 10000, &message, &err));
  BOOST_TEST(err == "no such symbol: pa_entry");
  Child oversized;
  BOOST_TEST(!oversized.start(kFake, {"handshake-too-long"}, "", 10000, &message, &err));
  BOOST_TEST(err == "the plugin server died while loading the plugin");
  BOOST_TEST(!oversized.load_timed_out());
  Child hung;
  BOOST_TEST(!hung.start(kFake, {"handshake-hangs"}, "", 300, &message, &err));
  BOOST_TEST(hung.load_timed_out());
  BOOST_TEST(!hung.running());
}

BOOST_AUTO_TEST_CASE(a_hung_child_times_out_and_is_stopped) {
  Child child;
  start(child, "hangs-on-second");
  Reply r{};
  BOOST_TEST((child.ask(triangle(1), 10000, &r) == Outcome::answered));
  BOOST_TEST((child.ask(triangle(2), 300, &r) == Outcome::timed_out));
  BOOST_TEST(!child.running());
}

BOOST_AUTO_TEST_CASE(a_dead_child_is_a_crash_with_its_exit_status) {
  Child child;
  start(child, "dies-on-second");
  std::vector<Reply> replies;
  const auto far = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  const std::vector<Outcome> out =
      child.ask_batch({triangle(1), triangle(2), triangle(3), triangle(4)}, 10000, far, &replies);
  // The outcomes of a prefix: up to and including the case it died on
  BOOST_REQUIRE(out.size() == 2u);
  BOOST_TEST((out[0] == Outcome::answered));
  BOOST_TEST((out[1] == Outcome::crashed));
  BOOST_TEST(WIFEXITED(child.exit_status()));
  BOOST_TEST(WEXITSTATUS(child.exit_status()) == 3);
  BOOST_TEST(!child.running());
}

BOOST_AUTO_TEST_CASE(half_a_reply_is_no_answer) {
  Child child;
  start(child, "half-reply-on-second");
  Reply r{};
  BOOST_TEST((child.ask(triangle(1), 10000, &r) == Outcome::answered));
  BOOST_TEST((child.ask(triangle(2), 10000, &r) == Outcome::crashed));
  BOOST_TEST(!child.running());
}

BOOST_AUTO_TEST_CASE(a_child_that_closes_its_pipe_and_lives_is_killed) {
  Child child;
  start(child, "closes-but-lives");
  Reply r{};
  BOOST_TEST((child.ask(triangle(1), 10000, &r) == Outcome::answered));
  BOOST_TEST((child.ask(triangle(2), 60000, &r) == Outcome::crashed));
  BOOST_TEST(!child.running());  // killed and reaped, not left to its sleep
}

BOOST_AUTO_TEST_CASE(past_the_deadline_a_batch_asks_nothing_and_stops_the_child) {
  Child child;
  start(child, "fragments");
  std::vector<Reply> replies;
  const auto past = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  BOOST_TEST(child.ask_batch({triangle(1), triangle(2)}, 10000, past, &replies).empty());
  BOOST_TEST(!child.running());  // no reply is left over to answer a later request
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
