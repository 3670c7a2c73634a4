[route]
,
