"""The rules of one tick, one phase a module, called in this order by :mod:`..loop`:

1. :mod:`sense` - perception and Algorithm 1's decision triggers;
2. :mod:`movement` - both sides move (formations from :mod:`formations`, mountains
   avoided with Adapting The Edge, :mod:`edge`);
3. :mod:`combat` - attacks, damage, deaths;
4. :mod:`outcome` - won, lost or timed out.
"""
