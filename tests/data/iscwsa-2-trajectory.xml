<?xml version="1.0" encoding="utf-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <trajectory uidWell="W-2" uidWellbore="B-2" uid="T-2">
    <nameWell>ISCWSA example well 2</nameWell>
    <nameWellbore>ISCWSA example well 2</nameWellbore>
    <name>Definitive survey</name>
    <trajectoryStation uid="S0">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">0</md>
      <tvd uom="ft">0</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S1">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">100</md>
      <tvd uom="ft">100</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S2">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">200</md>
      <tvd uom="ft">200</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S3">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">300</md>
      <tvd uom="ft">300</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S4">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">400</md>
      <tvd uom="ft">400</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S5">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">500</md>
      <tvd uom="ft">500</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S6">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">600</md>
      <tvd uom="ft">600</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S7">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">700</md>
      <tvd uom="ft">700</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S8">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">800</md>
      <tvd uom="ft">800</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S9">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">900</md>
      <tvd uom="ft">900</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S10">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1000</md>
      <tvd uom="ft">1000</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S11">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1100</md>
      <tvd uom="ft">1100</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S12">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1200</md>
      <tvd uom="ft">1200</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S13">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1300</md>
      <tvd uom="ft">1300</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S14">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1400</md>
      <tvd uom="ft">1400</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S15">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1500</md>
      <tvd uom="ft">1500</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S16">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1600</md>
      <tvd uom="ft">1600</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S17">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1700</md>
      <tvd uom="ft">1700</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S18">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1800</md>
      <tvd uom="ft">1800</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S19">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">1900</md>
      <tvd uom="ft">1900</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S20">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2000</md>
      <tvd uom="ft">2000</tvd>
      <incl uom="dega">0</incl>
      <azi uom="dega">0</azi>
    </trajectoryStation>
    <trajectoryStation uid="S21">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2100</md>
      <tvd uom="ft">2099.98</tvd>
      <incl uom="dega">2</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S22">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2200</md>
      <tvd uom="ft">2199.84</tvd>
      <incl uom="dega">4</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S23">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2300</md>
      <tvd uom="ft">2299.45</tvd>
      <incl uom="dega">6</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S24">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2400</md>
      <tvd uom="ft">2398.7</tvd>
      <incl uom="dega">8</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S25">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2500</md>
      <tvd uom="ft">2497.47</tvd>
      <incl uom="dega">10</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S26">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2600</md>
      <tvd uom="ft">2595.62</tvd>
      <incl uom="dega">12</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S27">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2700</md>
      <tvd uom="ft">2693.06</tvd>
      <incl uom="dega">14</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S28">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2800</md>
      <tvd uom="ft">2789.64</tvd>
      <incl uom="dega">16</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S29">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">2900</md>
      <tvd uom="ft">2885.27</tvd>
      <incl uom="dega">18</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S30">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3000</md>
      <tvd uom="ft">2979.82</tvd>
      <incl uom="dega">20</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S31">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3100</md>
      <tvd uom="ft">3073.17</tvd>
      <incl uom="dega">22</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S32">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3200</md>
      <tvd uom="ft">3165.21</tvd>
      <incl uom="dega">24</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S33">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3300</md>
      <tvd uom="ft">3255.84</tvd>
      <incl uom="dega">26</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S34">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3400</md>
      <tvd uom="ft">3344.94</tvd>
      <incl uom="dega">28</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S35">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3500</md>
      <tvd uom="ft">3432.39</tvd>
      <incl uom="dega">30</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S36">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3600</md>
      <tvd uom="ft">3518.11</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S37">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3700</md>
      <tvd uom="ft">3602.91</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S38">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3800</md>
      <tvd uom="ft">3687.72</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S39">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">3900</md>
      <tvd uom="ft">3772.52</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S40">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4000</md>
      <tvd uom="ft">3857.33</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S41">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4100</md>
      <tvd uom="ft">3942.13</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S42">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4200</md>
      <tvd uom="ft">4026.94</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S43">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4300</md>
      <tvd uom="ft">4111.74</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S44">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4400</md>
      <tvd uom="ft">4196.55</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S45">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4500</md>
      <tvd uom="ft">4281.35</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S46">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4600</md>
      <tvd uom="ft">4366.15</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S47">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4700</md>
      <tvd uom="ft">4450.96</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S48">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4800</md>
      <tvd uom="ft">4535.76</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S49">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">4900</md>
      <tvd uom="ft">4620.57</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S50">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5000</md>
      <tvd uom="ft">4705.37</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S51">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5100</md>
      <tvd uom="ft">4790.45</tvd>
      <incl uom="dega">31.46</incl>
      <azi uom="dega">7.61</azi>
    </trajectoryStation>
    <trajectoryStation uid="S52">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5200</md>
      <tvd uom="ft">4875.9</tvd>
      <incl uom="dega">31.17</incl>
      <azi uom="dega">13.36</azi>
    </trajectoryStation>
    <trajectoryStation uid="S53">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5300</md>
      <tvd uom="ft">4961.5</tvd>
      <incl uom="dega">31.13</incl>
      <azi uom="dega">19.16</azi>
    </trajectoryStation>
    <trajectoryStation uid="S54">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5400</md>
      <tvd uom="ft">5047.02</tvd>
      <incl uom="dega">31.36</incl>
      <azi uom="dega">24.93</azi>
    </trajectoryStation>
    <trajectoryStation uid="S55">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5500</md>
      <tvd uom="ft">5132.21</tvd>
      <incl uom="dega">31.84</incl>
      <azi uom="dega">30.58</azi>
    </trajectoryStation>
    <trajectoryStation uid="S56">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5525.54</md>
      <tvd uom="ft">5153.89</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">32</azi>
    </trajectoryStation>
    <trajectoryStation uid="S57">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5600</md>
      <tvd uom="ft">5217.19</tvd>
      <incl uom="dega">31.57</incl>
      <azi uom="dega">36.16</azi>
    </trajectoryStation>
    <trajectoryStation uid="S58">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5700</md>
      <tvd uom="ft">5302.57</tvd>
      <incl uom="dega">31.22</incl>
      <azi uom="dega">41.88</azi>
    </trajectoryStation>
    <trajectoryStation uid="S59">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5800</md>
      <tvd uom="ft">5388.16</tvd>
      <incl uom="dega">31.12</incl>
      <azi uom="dega">47.68</azi>
    </trajectoryStation>
    <trajectoryStation uid="S60">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">5900</md>
      <tvd uom="ft">5473.72</tvd>
      <incl uom="dega">31.28</incl>
      <azi uom="dega">53.46</azi>
    </trajectoryStation>
    <trajectoryStation uid="S61">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6000</md>
      <tvd uom="ft">5559.01</tvd>
      <incl uom="dega">31.69</incl>
      <azi uom="dega">59.15</azi>
    </trajectoryStation>
    <trajectoryStation uid="S62">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6051.08</md>
      <tvd uom="ft">5602.41</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">62</azi>
    </trajectoryStation>
    <trajectoryStation uid="S63">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6100</md>
      <tvd uom="ft">5643.96</tvd>
      <incl uom="dega">31.7</incl>
      <azi uom="dega">64.72</azi>
    </trajectoryStation>
    <trajectoryStation uid="S64">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6200</md>
      <tvd uom="ft">5729.25</tvd>
      <incl uom="dega">31.28</incl>
      <azi uom="dega">70.41</azi>
    </trajectoryStation>
    <trajectoryStation uid="S65">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6300</md>
      <tvd uom="ft">5814.81</tvd>
      <incl uom="dega">31.12</incl>
      <azi uom="dega">76.2</azi>
    </trajectoryStation>
    <trajectoryStation uid="S66">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6400</md>
      <tvd uom="ft">5900.4</tvd>
      <incl uom="dega">31.21</incl>
      <azi uom="dega">81.99</azi>
    </trajectoryStation>
    <trajectoryStation uid="S67">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6500</md>
      <tvd uom="ft">5985.78</tvd>
      <incl uom="dega">31.56</incl>
      <azi uom="dega">87.71</azi>
    </trajectoryStation>
    <trajectoryStation uid="S68">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6576.62</md>
      <tvd uom="ft">6050.93</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">92</azi>
    </trajectoryStation>
    <trajectoryStation uid="S69">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6600</md>
      <tvd uom="ft">6070.77</tvd>
      <incl uom="dega">31.85</incl>
      <azi uom="dega">93.3</azi>
    </trajectoryStation>
    <trajectoryStation uid="S70">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6700</md>
      <tvd uom="ft">6155.95</tvd>
      <incl uom="dega">31.37</incl>
      <azi uom="dega">98.95</azi>
    </trajectoryStation>
    <trajectoryStation uid="S71">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6800</md>
      <tvd uom="ft">6241.46</tvd>
      <incl uom="dega">31.13</incl>
      <azi uom="dega">104.71</azi>
    </trajectoryStation>
    <trajectoryStation uid="S72">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">6900</md>
      <tvd uom="ft">6327.07</tvd>
      <incl uom="dega">31.16</incl>
      <azi uom="dega">110.52</azi>
    </trajectoryStation>
    <trajectoryStation uid="S73">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7000</md>
      <tvd uom="ft">6412.53</tvd>
      <incl uom="dega">31.45</incl>
      <azi uom="dega">116.26</azi>
    </trajectoryStation>
    <trajectoryStation uid="S74">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7100</md>
      <tvd uom="ft">6497.61</tvd>
      <incl uom="dega">31.99</incl>
      <azi uom="dega">121.88</azi>
    </trajectoryStation>
    <trajectoryStation uid="S75">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7102.16</md>
      <tvd uom="ft">6499.44</tvd>
      <incl uom="dega">32</incl>
      <azi uom="dega">122</azi>
    </trajectoryStation>
    <trajectoryStation uid="S76">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7200</md>
      <tvd uom="ft">6582.9</tvd>
      <incl uom="dega">30.95</incl>
      <azi uom="dega">127.25</azi>
    </trajectoryStation>
    <trajectoryStation uid="S77">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7300</md>
      <tvd uom="ft">6669.06</tvd>
      <incl uom="dega">30.11</incl>
      <azi uom="dega">132.92</azi>
    </trajectoryStation>
    <trajectoryStation uid="S78">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7400</md>
      <tvd uom="ft">6755.84</tvd>
      <incl uom="dega">29.52</incl>
      <azi uom="dega">138.84</azi>
    </trajectoryStation>
    <trajectoryStation uid="S79">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7500</md>
      <tvd uom="ft">6843.01</tvd>
      <incl uom="dega">29.21</incl>
      <azi uom="dega">144.93</azi>
    </trajectoryStation>
    <trajectoryStation uid="S80">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7600</md>
      <tvd uom="ft">6930.33</tvd>
      <incl uom="dega">29.17</incl>
      <azi uom="dega">151.08</azi>
    </trajectoryStation>
    <trajectoryStation uid="S81">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7700</md>
      <tvd uom="ft">7017.56</tvd>
      <incl uom="dega">29.42</incl>
      <azi uom="dega">157.19</azi>
    </trajectoryStation>
    <trajectoryStation uid="S82">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7800</md>
      <tvd uom="ft">7104.46</tvd>
      <incl uom="dega">29.94</incl>
      <azi uom="dega">163.17</azi>
    </trajectoryStation>
    <trajectoryStation uid="S83">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">7900</md>
      <tvd uom="ft">7190.8</tvd>
      <incl uom="dega">30.71</incl>
      <azi uom="dega">168.91</azi>
    </trajectoryStation>
    <trajectoryStation uid="S84">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8000</md>
      <tvd uom="ft">7276.33</tvd>
      <incl uom="dega">31.73</incl>
      <azi uom="dega">174.35</azi>
    </trajectoryStation>
    <trajectoryStation uid="S85">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8100</md>
      <tvd uom="ft">7360.82</tvd>
      <incl uom="dega">32.97</incl>
      <azi uom="dega">179.46</azi>
    </trajectoryStation>
    <trajectoryStation uid="S86">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8200</md>
      <tvd uom="ft">7444.05</tvd>
      <incl uom="dega">34.4</incl>
      <azi uom="dega">184.22</azi>
    </trajectoryStation>
    <trajectoryStation uid="S87">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8300</md>
      <tvd uom="ft">7525.78</tvd>
      <incl uom="dega">36</incl>
      <azi uom="dega">188.63</azi>
    </trajectoryStation>
    <trajectoryStation uid="S88">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8400</md>
      <tvd uom="ft">7605.79</tvd>
      <incl uom="dega">37.75</incl>
      <azi uom="dega">192.69</azi>
    </trajectoryStation>
    <trajectoryStation uid="S89">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8500</md>
      <tvd uom="ft">7683.85</tvd>
      <incl uom="dega">39.62</incl>
      <azi uom="dega">196.43</azi>
    </trajectoryStation>
    <trajectoryStation uid="S90">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8600</md>
      <tvd uom="ft">7759.76</tvd>
      <incl uom="dega">41.61</incl>
      <azi uom="dega">199.88</azi>
    </trajectoryStation>
    <trajectoryStation uid="S91">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8700</md>
      <tvd uom="ft">7833.31</tvd>
      <incl uom="dega">43.7</incl>
      <azi uom="dega">203.07</azi>
    </trajectoryStation>
    <trajectoryStation uid="S92">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8800</md>
      <tvd uom="ft">7904.3</tvd>
      <incl uom="dega">45.86</incl>
      <azi uom="dega">206.02</azi>
    </trajectoryStation>
    <trajectoryStation uid="S93">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">8900</md>
      <tvd uom="ft">7972.53</tvd>
      <incl uom="dega">48.1</incl>
      <azi uom="dega">208.75</azi>
    </trajectoryStation>
    <trajectoryStation uid="S94">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9000</md>
      <tvd uom="ft">8037.81</tvd>
      <incl uom="dega">50.4</incl>
      <azi uom="dega">211.3</azi>
    </trajectoryStation>
    <trajectoryStation uid="S95">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9100</md>
      <tvd uom="ft">8099.96</tvd>
      <incl uom="dega">52.75</incl>
      <azi uom="dega">213.68</azi>
    </trajectoryStation>
    <trajectoryStation uid="S96">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9200</md>
      <tvd uom="ft">8158.82</tvd>
      <incl uom="dega">55.14</incl>
      <azi uom="dega">215.92</azi>
    </trajectoryStation>
    <trajectoryStation uid="S97">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9300</md>
      <tvd uom="ft">8214.23</tvd>
      <incl uom="dega">57.57</incl>
      <azi uom="dega">218.03</azi>
    </trajectoryStation>
    <trajectoryStation uid="S98">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9398.5</md>
      <tvd uom="ft">8265.27</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S99">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9400</md>
      <tvd uom="ft">8266.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S100">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9500</md>
      <tvd uom="ft">8316.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S101">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9600</md>
      <tvd uom="ft">8366.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S102">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9700</md>
      <tvd uom="ft">8416.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S103">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9800</md>
      <tvd uom="ft">8466.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S104">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">9900</md>
      <tvd uom="ft">8516.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S105">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10000</md>
      <tvd uom="ft">8566.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S106">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10100</md>
      <tvd uom="ft">8616.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S107">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10200</md>
      <tvd uom="ft">8666.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S108">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10300</md>
      <tvd uom="ft">8716.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S109">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10400</md>
      <tvd uom="ft">8766.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S110">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10500</md>
      <tvd uom="ft">8816.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S111">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10600</md>
      <tvd uom="ft">8866.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S112">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10700</md>
      <tvd uom="ft">8916.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S113">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10800</md>
      <tvd uom="ft">8966.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S114">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">10900</md>
      <tvd uom="ft">9016.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S115">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11000</md>
      <tvd uom="ft">9066.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S116">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11100</md>
      <tvd uom="ft">9116.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S117">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11200</md>
      <tvd uom="ft">9166.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S118">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11300</md>
      <tvd uom="ft">9216.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S119">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11400</md>
      <tvd uom="ft">9266.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S120">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11500</md>
      <tvd uom="ft">9316.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S121">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11600</md>
      <tvd uom="ft">9366.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S122">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11700</md>
      <tvd uom="ft">9416.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S123">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11800</md>
      <tvd uom="ft">9466.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S124">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">11900</md>
      <tvd uom="ft">9516.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S125">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12000</md>
      <tvd uom="ft">9566.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S126">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12100</md>
      <tvd uom="ft">9616.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S127">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12200</md>
      <tvd uom="ft">9666.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S128">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12300</md>
      <tvd uom="ft">9716.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S129">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12400</md>
      <tvd uom="ft">9766.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
    <trajectoryStation uid="S130">
      <typeTrajStation>MWD</typeTrajStation>
      <md uom="ft">12500</md>
      <tvd uom="ft">9816.02</tvd>
      <incl uom="dega">60</incl>
      <azi uom="dega">220</azi>
    </trajectoryStation>
  </trajectory>
</trajectorys>
