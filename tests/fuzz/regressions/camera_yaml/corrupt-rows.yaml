%YAML:1.0
---
image_width: 1280
image_height: 960
camera_matrix: !!opencv-matrix
   rows: Ñ
   cols: 3
   dt: d
   Data: [ 1.0e+03, 0., 639.5, 0., 1.0e+03, 479.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ -0.2, 0.05, 0.001, -0.002 ]
avg_reprojection_error: 0.21
views: 12
