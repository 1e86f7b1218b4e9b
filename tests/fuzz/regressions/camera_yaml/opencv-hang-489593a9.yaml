%YAML:1.0
---imqge_ÿÿÿÿheight: 959
ca--
image_width: 1280
image_height: 960
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.0e+03, 0., 639.5, 0., 1.0e+03, 479.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.2, 0.05, 0., 0., 0. ]
avg_reprojection_error: 0.21Nortirix
   rowor: 0.21:15

