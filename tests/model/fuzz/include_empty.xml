<rotordrop format="1"><include file=""/></rotordrop>
