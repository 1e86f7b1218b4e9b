%YAML:1.0
---ã¦¾²L:0
1.---
image_ight: 96