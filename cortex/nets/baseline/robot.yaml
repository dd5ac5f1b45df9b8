# A field player of the baseline opponent (docs/baseline.md): TacticBaseline
# and what it reaches. Its own nets are here (generate.py writes them); the
# behaviours it shares with the team (BehaviorHalt,
# BehaviorFoulDefend, BehaviorDroppedBall) are the team's.
root: TacticBaseline
level: team_organizer
nets: [., ../team]
