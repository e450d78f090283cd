<robot name="r">
  <link name="base">
    <inertial>
      <inertia ixx="1" ixy="x" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
</robot>
