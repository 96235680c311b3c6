int pel_host_placeholder = 0;
