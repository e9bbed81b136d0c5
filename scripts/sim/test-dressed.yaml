# Furnished rooms for the validation and test checks (val/*-dressed,
# test/*-dressed): the presets' rooms, furniture, people and paths of the
# same seeds, with 70 % of the sofas, beds, shelves and tables dressed
# (cushions, throw pillows, blankets, duvets, clothes, rows of books and
# boxes, things on table tops; scene.furniture_dressing_probability,
# docs/simulator.md). How a model set copes with rooms busier than the
# presets' bare furniture; the test folders are never used for training or
# for choosing anything.
scene: {furniture_dressing_probability: 0.7}
