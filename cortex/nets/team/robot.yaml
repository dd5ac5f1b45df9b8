# A field player of the team (docs/nets.md): the thesis' tactic TacticBase
# and everything it reaches. Nets are resolved by name in this directory
# (role.RoleAttacker is RoleAttacker.pnml, behavior.BehaviorBaseAttack is
# BehaviorBaseAttack.pnml, ...).
root: TacticBase
level: team_organizer
nets: .
