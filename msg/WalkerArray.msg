# The Costmap's tracked walkers (~walkers), from Costmap to Planner; ~moving_obstacles draws the
# same walkers for rviz.
Header header      # frame_id: the Costmap's global_frame; stamp: when the walkers are where they are
Walker[] walkers
