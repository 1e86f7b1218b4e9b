%YAML:1.0
---%YAML:0
1.---
image_width: 128
image0
image_height: 96