# Cut short inside a quoted string.
# expect line 8: constellations[0].description | cut short
world:
  room: {size: [8, 6, 2.6]}
object_types: []
robot: {}
constellations:
  - description: "as demon