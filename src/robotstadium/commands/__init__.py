"""Command-line modules of the stages that are part of the robot (behavior, stadium, GameController):
they sit here, above the stages, so that no stage imports typer."""
