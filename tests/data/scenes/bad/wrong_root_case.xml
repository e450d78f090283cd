<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the root tag <Scene> is case-sensitive. -->
<scene name="Bad">
</scene>
