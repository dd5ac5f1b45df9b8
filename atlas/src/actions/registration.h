#pragma once
// Each source file of actions registers its own.

#include <string>

#include "petrel/atlas/primitive_actions.h"

namespace petrel::atlas::internal {

// Where the actions of one robot go: its host and its registry.
struct Registrar {
  ActionHost* host;
  cortex::ActionRegistry* registry;
  template <typename T>
  void Add(const std::string& name) const {
    RegisterAction<T>(name, host, registry);
  }
};

void RegisterBallActions(const Registrar& r);      // ball_actions.cpp
void RegisterAttackActions(const Registrar& r);    // attack_actions.cpp
void RegisterDefendActions(const Registrar& r);    // defend_actions.cpp
void RegisterSetPieceActions(const Registrar& r);  // set_piece_actions.cpp

}  // namespace petrel::atlas::internal
