<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad input: the included object file does not exist. -->
<ManipulationObject name="Box">
    <File>objects/this_file_does_not_exist.xml</File>
</ManipulationObject>
