# The goalkeeper (docs/nets.md): TacticKeeper, RoleKeeper and BehaviorKeepGoal,
# in the same formalism as the field players' nets beside it.
root: TacticKeeper
level: team_organizer
nets: .
