<rotordrop format="1"><simulation end_time="1e300" output_interval="1e-300"/></rotordrop>
