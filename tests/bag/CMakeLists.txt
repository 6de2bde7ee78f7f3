# ROS 2 readers: the CDR decoder, the sqlite3 (.db3) and the MCAP storage.
sn_add_test(cdr_imu_test SOURCES cdr_imu_test.cc LIBS sensornoise::bag)
