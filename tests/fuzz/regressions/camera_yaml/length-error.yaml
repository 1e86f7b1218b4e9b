%YAML:1.0#---
image_width: 1280
image_heig›t: 960
camera_matrix: !!opencv-matrix
   row cols: 3
   dt: d
   : d
   data: [ 1.0e+03, 0., 639.5, 0., 1.0e+03, 479.5, 0., 0., 1. ]
distortion_coeffici‡nts: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ -0.2, 0.05, 0.001, -ÖÑÏÏ2 ]
avg_reprojection_error: 0.21
viewc: 12
