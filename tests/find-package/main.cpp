// Uses the installed Petrel headers and libraries: a Petri net built and run
// with the cortex, a Markov chain solved by its analysis (no Eigen header in
// sight either), and the bus's plain types and a participant, with no Fast
// DDS header in sight.
#include <cmath>
#include <iostream>

#include "petrel/comms/participant.h"
#include "petrel/comms/topics.h"
#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/analysis/steady_state.h"
#include "petrel/cortex/net.h"
#include "petrel/cortex/reachability.h"
#include "petrel/wisdom/referee_command.h"

int main() {
  // A two-place cycle: one token going round.
  petrel::cortex::PetriNet net("cycle");
  const auto a = net.AddPlace("A", 1);
  const auto b = net.AddPlace("B", 0);
  const auto t1 = net.AddTransition("T1");
  const auto t2 = net.AddTransition("T2");
  net.AddArc(a, t1);
  net.AddArc(t1, b);
  net.AddArc(b, t2);
  net.AddArc(t2, a);
  const auto graph = petrel::cortex::ExploreReachability(net, {});
  if (graph.states != 2) return 1;

  // The same cycle as a CTMC (A -> B at rate 1, B -> A at rate 2): pi(A) = 2/3.
  const auto chain = petrel::cortex::MakeCtmc(2, {{0, 1, 1.0}, {1, 0, 2.0}}, {1.0, 0.0});
  const auto steady = petrel::cortex::SolveSteadyState(chain);
  if (std::abs(steady.probabilities[0] - 2.0 / 3.0) > 1e-12) return 1;

  const auto& topics = petrel::comms::AllTopics();
  if (topics.size() != 14 || !petrel::wisdom::ParseRefereeCommand("DROP_BALL")) return 1;
  petrel::comms::ParticipantConfig config;
  config.domain_id = 39;
  config.team = "consumer";
  auto participant = petrel::comms::Participant::Create(config);
  auto writer = participant->CreateWriter<petrel::wisdom::RefereeCommand>();
  std::cout << "consumer: a net of " << graph.states << " states, pi(A) " << steady.probabilities[0]
            << ", " << topics.size() << " topics, a writer on " << writer->topic_name() << "\n";
  return 0;
}
