<?xml version="1.0"?>
<opencv_storage>
<model>para</model>
<image_size>640 480</image_size>
<principal_point>320 240</principal_point>
<r_vl>200</r_vl>
</opencv_storage>
