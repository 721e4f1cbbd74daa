# The desktop application driven through its real widgets (QTest mouse, tablet and touch
# events) under a private X server: QOpenGLWidget needs a real GL platform.
ug_add_test(NAME tst_mainwindow SOURCES tst_mainwindow.cpp LIBS ug::ui LABELS ui XVFB TIMEOUT 170)
ug_add_test(NAME tst_undobudget SOURCES tst_undobudget.cpp LIBS ug::ui LABELS ui TIMEOUT 60)
# The timeline, onion skin, flipbook, guides, ripple re-runs and rehearsal, through the window.
ug_add_test(NAME tst_timelinedock SOURCES tst_timelinedock.cpp LIBS ug::ui LABELS ui XVFB TIMEOUT 120)
# A frame's recorded input made through the window replays to the frame, whatever was done to it.
ug_add_test(NAME tst_recordings SOURCES tst_recordings.cpp LIBS ug::ui LABELS ui XVFB TIMEOUT 150)
ug_add_test(NAME tst_exportdialog SOURCES tst_exportdialog.cpp LIBS ug::ui LABELS ui export XVFB TIMEOUT 120)
# File > Record Session: a whole sitting in the window replays headless to the same shot.
ug_add_test(NAME tst_sessionrecording SOURCES tst_sessionrecording.cpp LIBS ug::ui LABELS ui input XVFB TIMEOUT 150)
# The window's simulation backend: GL on the worker thread, its fallback and its reason.
if(TARGET ug::sim_gl)
    ug_add_test(NAME tst_backend SOURCES tst_backend.cpp LIBS ug::ui ug::sim_gl LABELS ui gl XVFB TIMEOUT 120)
endif()
# Input > Camera Table: a recorded infrared video as the table's camera, and its calibration.
if(TARGET ugFtirSynth)
    ug_add_test(NAME tst_cameratable SOURCES tst_cameratable.cpp LIBS ug::ui ugFtirSynth opencv_imgproc opencv_videoio
                LABELS ui input XVFB TIMEOUT 120)
endif()
