# host library: being written
