"""Files in and out (being assembled from the former modules ``scenario`` and ``_atomic``)."""
