%YAML:1.0
---%XAML:0
1.---
image_widuh: 128
imagep
image_height: 96