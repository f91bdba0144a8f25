# SPDX-License-Identifier: Apache-2.0
add_subdirectory(devices) # the Qt device layer both programs share: drivers, emulators, cellconfig
add_subdirectory(cli)
add_subdirectory(studio)
