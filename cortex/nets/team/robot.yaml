# A field player of the team (docs/nets.md): the thesis' tactic TacticBase
# and everything it reaches. Nets are resolved by name in this directory
# (action.RoleAttacker at the TeamOrganizer level is RoleAttacker.pnml, ...).
root: TacticBase
level: team_organizer
nets: .
