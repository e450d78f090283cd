<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: <Light> is no child of a scene. -->
<Scene name="Bad">
    <Light name="sun"/>
</Scene>
