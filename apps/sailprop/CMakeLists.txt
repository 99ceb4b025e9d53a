# sailprop
