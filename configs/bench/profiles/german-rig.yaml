# Channel map of a German-locale rig export (configs/bench/rig-exports/front-step-17V-de.csv):
# a metadata block above the header, ';' between fields, decimal commas, torque in Nm.
#   asc check configs/bench/rig-exports/front-step-17V-de.csv --profile configs/bench/profiles/german-rig.yaml
channels:
  time: Zeit             # short form: the recorded name; the unit comes from the header ([s])
  voltage: Spannung
  current: Strom
  torque:
    name: Moment
    unit: Nm             # the header says [Nm] too; a disagreement would be an error
    scale: 1.0           # value = recorded * scale + offset, in the unit above
    offset: 0.0
  angle: Winkel
decimal: ","
delimiter: ";"
conditions:              # defaults where the file and the command line state none
  test: voltage_step
  actuator: front
