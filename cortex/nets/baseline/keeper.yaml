# The baseline opponent's keeper (docs/baseline.md): TacticBaselineKeeper, on
# its goal line; BehaviorHalt and BehaviorMove2StartPosition are the team's.
root: TacticBaselineKeeper
level: team_organizer
nets: [., ../team]
