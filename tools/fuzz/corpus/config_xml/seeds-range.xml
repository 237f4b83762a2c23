<experiment><task name="maze/u"/><pipeline name="lwm"/>
<seeds first="5" count="3"/></experiment>
