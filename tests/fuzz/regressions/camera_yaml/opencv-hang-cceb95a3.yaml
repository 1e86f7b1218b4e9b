%YAML:1.0
---%YzAML:0
1.---
imageth: 128
image0
image_hei.---ght: 96