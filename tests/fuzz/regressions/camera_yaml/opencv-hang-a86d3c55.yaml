%YAML:1.0
---%XAML:0
1.---
image_width: 128
i