# Cut short after object_types; what remains is valid YAML.
# expect line 4: robot | missing
# expect line 4: constellations | missing
world:
  room: {size: [8, 6, 2.6]}
object_types:
  - {name: cup, size: [0.08, 0.08, 0.1]}
