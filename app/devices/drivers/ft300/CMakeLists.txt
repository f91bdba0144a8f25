# SPDX-License-Identifier: Apache-2.0
# snapid_ft300: the real Robotiq FT300 drivers behind cell::ForceSensor -- serial (Modbus RTU
# set-up with Qt SerialBus, the 100 Hz binary stream with Qt SerialPort) and the URCap's TCP
# stream (Qt Network). I/O runs on a thread per sensor.
find_package(Qt6 REQUIRED COMPONENTS Core Network SerialPort SerialBus)

add_library(snapid_ft300 STATIC
  SampleFanout.cpp
  StallWatch.cpp
  Ft300SerialLink.cpp
  Ft300SerialSensor.cpp
  UrcapStreamLink.cpp
  UrcapStreamSensor.cpp
)
set_target_properties(snapid_ft300 PROPERTIES AUTOMOC ON)
target_include_directories(snapid_ft300 PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_ft300 PUBLIC snapid_cell Qt6::Core Qt6::Network Qt6::SerialPort
                                          Qt6::SerialBus)
