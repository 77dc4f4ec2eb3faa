"""Top-drive control: blocks (filters, delays, VFD, PI/PID/PI², limiter), the compiled chain of
Shor (2016) Fig. 5.2/5.7/5.14, controllers with their frequency responses, set points and
tuning."""
