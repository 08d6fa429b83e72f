% TSKMSTR task library: one clause per taught task.

