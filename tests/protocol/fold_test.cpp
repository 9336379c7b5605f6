// A Tick rides in the Transition of the step before it (wire version 6):
// exact checks of FoldNextTicks on the referee's effects and of how a reader
// takes a Transition that carries one (common/protocol/role.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "common/protocol/role.hpp"

namespace lamas::protocol {
namespace {

constexpr std::uint64_t kRun = 7;

wire::Tick TickAt(std::uint64_t step, std::uint64_t run = kRun) {
  wire::Tick tick;
  tick.run_id(run);
  tick.step(step);
  tick.old_state(static_cast<std::int32_t>(step) + 100);
  return tick;
}

wire::Transition TransitionAt(std::uint64_t step) {
  wire::Transition transition;
  transition.run_id(kRun);
  transition.step(step);
  transition.new_state(static_cast<std::int32_t>(step) + 101);
  return transition;
}

wire::EpisodeReport ReportOf(std::uint32_t episode) {
  wire::EpisodeReport report;
  report.run_id(kRun);
  report.episode(episode);
  return report;
}

// What the effects are, one word each: "transition(3)+tick(4)", "tick(5)",
// "report(0)", "log".
std::vector<std::string> Describe(const Outbox& out) {
  std::vector<std::string> words;
  for (const Effect& e : out.effects) {
    const auto* p = std::get_if<Payload>(&e);
    if (p == nullptr) {
      words.push_back("log");
    } else if (const auto* t = std::get_if<wire::Tick>(p)) {
      words.push_back("tick(" + std::to_string(t->step()) + ")");
    } else if (const auto* tr = std::get_if<wire::Transition>(p)) {
      std::string word = "transition(" + std::to_string(tr->step()) + ")";
      for (const wire::Tick& next : tr->next_tick())
        word += "+tick(" + std::to_string(next.step()) + ")";
      words.push_back(word);
    } else if (const auto* r = std::get_if<wire::EpisodeReport>(p)) {
      words.push_back("report(" + std::to_string(r->episode()) + ")");
    }
  }
  return words;
}

using Words = std::vector<std::string>;

TEST(FoldNextTicks, TheNextStepsTickGoesIntoTheTransitionAndLeavesItsPlace) {
  Outbox out;
  out.publish(TransitionAt(3));
  out.log("a line");
  out.publish(ReportOf(0));  // an async episode end between them
  out.publish(TickAt(4));
  FoldNextTicks(out);
  EXPECT_EQ(Describe(out), (Words{"transition(3)+tick(4)", "log", "report(0)"}));
  const auto& folded =
      std::get<wire::Transition>(std::get<Payload>(out.effects[0])).next_tick().front();
  EXPECT_EQ(folded.old_state(), 104);  // the Tick itself, whole
}

TEST(FoldNextTicks, ATickOfAnotherStepOrRunOrWithoutATransitionBeforeItStaysAlone) {
  Outbox out;
  out.publish(TickAt(3));  // no Transition before it
  out.publish(TransitionAt(3));
  out.publish(TickAt(3));            // the same step: a re-announcement
  out.publish(TickAt(4, kRun + 1));  // another run
  out.publish(TickAt(5));            // not the next step
  FoldNextTicks(out);
  EXPECT_EQ(Describe(out), (Words{"tick(3)", "transition(3)", "tick(3)", "tick(4)", "tick(5)"}));
}

TEST(FoldNextTicks, ReAnnouncedPendingStepsFoldPairwiseAndEachTransitionTakesOneTick) {
  Outbox out;  // the referee's stalled(): every pending step's Tick and Transition, then the step
               // collected
  out.publish(TickAt(6));
  out.publish(TransitionAt(6));
  out.publish(TickAt(7));
  out.publish(TransitionAt(7));
  out.publish(TickAt(8));
  out.publish(TickAt(8));  // the Transition already holds one
  FoldNextTicks(out);
  EXPECT_EQ(Describe(out),
            (Words{"tick(6)", "transition(6)+tick(7)", "transition(7)+tick(8)", "tick(8)"}));
}

TEST(FoldNextTicks, OnlyTheEffectsFromTheGivenIndexAreLookedAt) {
  Outbox out;
  out.publish(TransitionAt(1));  // an earlier call's, already sent as it is
  const std::size_t from = out.effects.size();
  out.publish(TickAt(2));
  FoldNextTicks(out, from);
  EXPECT_EQ(Describe(out), (Words{"transition(1)", "tick(2)"}));
}

TEST(ForEachUnfolded, ATransitionWithATickIsTheTransitionThenTheTickFromTheSameWriter) {
  wire::Transition transition = TransitionAt(3);
  transition.next_tick().push_back(TickAt(4));
  const Payload payload(transition);
  std::vector<std::string> seen;
  ForEachUnfolded(Input(Delivery{&payload, 42}), [&](const Input& in) {
    const auto& d = std::get<Delivery>(in);
    EXPECT_EQ(d.writer, 42u);
    seen.push_back(TopicName(TopicOf(*d.payload)) + std::string("(") +
                   std::to_string(std::visit(
                       [](const auto& s) -> std::uint64_t {
                         if constexpr (requires { s.step(); })
                           return s.step();
                         else
                           return 0;
                       },
                       *d.payload)) +
                   ")");
  });
  EXPECT_EQ(seen, (Words{"transition(3)", "tick(4)"}));
}

TEST(ForEachUnfolded, AnyOtherInputIsHandledOnceAsItIs) {
  const Payload transition(TransitionAt(3));
  const Payload tick(TickAt(3));
  int calls = 0;
  for (const Input& in : {Input(Delivery{&transition, 1}), Input(Delivery{&tick, 1}),
                          Input(WritersMatched{Topic::kAction, 2})}) {
    int before = calls;
    ForEachUnfolded(in, [&](const Input& seen) {
      ++calls;
      EXPECT_EQ(seen.index(), in.index());
    });
    EXPECT_EQ(calls, before + 1);
  }
}

}  // namespace
}  // namespace lamas::protocol
