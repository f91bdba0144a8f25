# snapid_cells: cell descriptions (which robot and sensor, where, procedure, safety limits) and
# opening the devices of a described cell: the virtual cell, or a UR3 with an FT300.
add_library(snapid_cells STATIC
  CellDescription.cpp
)
target_include_directories(snapid_cells PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_cells PUBLIC snapid_cell)
