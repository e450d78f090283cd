<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: only attribute 'name' is allowed on <Scene>. -->
<Scene name="Bad" version="2">
</Scene>
