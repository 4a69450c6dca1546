<?xml version="1.0" encoding="UTF-8"?>

<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:gml="http://www.opengis.net/gml">
  <rcr:nodelist>
    <gml:Node gml:id="0">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="2">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="3">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="4">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="5">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="6">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="7">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="8">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="9">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="10">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="11">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="12">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="13">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="14">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="15">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="16">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="17">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="18">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="19">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="20">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="21">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="22">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="23">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="24">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="25">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="26">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="27">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="28">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="29">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="30">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="31">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="32">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="33">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="34">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="35">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="36">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="37">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="38">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="39">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="40">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="41">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="42">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="43">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="44">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="45">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="46">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="47">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="48">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="49">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="50">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="51">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="52">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="53">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="54">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="55">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="56">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="57">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="58">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="59">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="60">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="61">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="62">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="63">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="64">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="65">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="66">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="67">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="68">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="69">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="70">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="71">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="72">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="73">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="74">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="75">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="76">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="77">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="78">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="79">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="80">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="81">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="82">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="83">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="84">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="85">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="86">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="87">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="88">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="89">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="90">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="91">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="92">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="93">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="94">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="95">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="96">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="97">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="98">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="99">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="100">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="101">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="102">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="103">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="104">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="105">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="106">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="107">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="108">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="109">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="110">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="111">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="112">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="113">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="114">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="115">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="116">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="117">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="118">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="119">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="120">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="121">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="122">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="123">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="124">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="125">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="126">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="127">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="128">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="129">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="130">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="131">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,6.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="132">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="133">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,29.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="134">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="135">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="136">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="137">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,31.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="138">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="139">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="140">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="141">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,53.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="142">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="143">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="144">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="145">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="146">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="147">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="148">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="149">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="150">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="151">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="152">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="153">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="154">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="155">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="156">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="157">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="158">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="159">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="160">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="161">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="162">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="163">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="164">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="165">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="166">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="167">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="168">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="169">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="170">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="171">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="172">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="173">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="174">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="175">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="176">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="177">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="178">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="179">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="180">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="181">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="182">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="183">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="184">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="185">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="186">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="187">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="188">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="189">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="190">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="191">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="192">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="193">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="194">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="195">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="196">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="197">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="198">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="199">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="200">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="201">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="202">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="203">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="204">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="205">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="206">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="207">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="208">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="209">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="210">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="211">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="212">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="213">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="214">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="215">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="216">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="217">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="218">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="219">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="220">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="221">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="222">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="223">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="224">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="225">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="226">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="227">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="228">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="229">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="230">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="231">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="232">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="233">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="234">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="235">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="236">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="237">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="238">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="239">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="240">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="241">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="242">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="243">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="244">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="245">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="246">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="247">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="248">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="249">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="250">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="251">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="252">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="253">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="254">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="255">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="256">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="257">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="258">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="259">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="260">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="261">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="262">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="263">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="264">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="265">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="266">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="267">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="268">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="269">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="270">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="271">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="272">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="273">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="274">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="275">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,66.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="276">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="277">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,89.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="278">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="279">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="280">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="281">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,91.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="282">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="283">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="284">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="285">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,113.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="286">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="287">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="288">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="289">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="290">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="291">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="292">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="293">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="294">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="295">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="296">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="297">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="298">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="299">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="300">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="301">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="302">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="303">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="304">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="305">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="306">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="307">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="308">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="309">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="310">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="311">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="312">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="313">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="314">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="315">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="316">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="317">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="318">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="319">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="320">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="321">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="322">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="323">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="324">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="325">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="326">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="327">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="328">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="329">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="330">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="331">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="332">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="333">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="334">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="335">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="336">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="337">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="338">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="339">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="340">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="341">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="342">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="343">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="344">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="345">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="346">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="347">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="348">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="349">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="350">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="351">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="352">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="353">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="354">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="355">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="356">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="357">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="358">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="359">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="360">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="361">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="362">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="363">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="364">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="365">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="366">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="367">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="368">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="369">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="370">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="371">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="372">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="373">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="374">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="375">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="376">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="377">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="378">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="379">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="380">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="381">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="382">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="383">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="384">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="385">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="386">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="387">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="388">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="389">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="390">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="391">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="392">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="393">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="394">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="395">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="396">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="397">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="398">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="399">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="400">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="401">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="402">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="403">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="404">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="405">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="406">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="407">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="408">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="409">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="410">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="411">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="412">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="413">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="414">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="415">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="416">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="417">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="418">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="419">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,126.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="420">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="421">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,149.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="422">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="423">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="424">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="425">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,151.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="426">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="427">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="428">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="429">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,173.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="430">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="431">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="432">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="433">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="434">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="435">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="436">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="437">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="438">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="439">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="440">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="441">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="442">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="443">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="444">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="445">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="446">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="447">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="448">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="449">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="450">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="451">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="452">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="453">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="454">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="455">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="456">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="457">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="458">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="459">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="460">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="461">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="462">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="463">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="464">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="465">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="466">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="467">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="468">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="469">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="470">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="471">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="472">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="473">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="474">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="475">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="476">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="477">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="478">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="479">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="480">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="481">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="482">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="483">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="484">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="485">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="486">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="487">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="488">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="489">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="490">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="491">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="492">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="493">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="494">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="495">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="496">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="497">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="498">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="499">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="500">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="501">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="502">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="503">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="504">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="505">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="506">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="507">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="508">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="509">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="510">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="511">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="512">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="513">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="514">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="515">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="516">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="517">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="518">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="519">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="520">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="521">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="522">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="523">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="524">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="525">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="526">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="527">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="528">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="529">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="530">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="531">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="532">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="533">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="534">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="535">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="536">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="537">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="538">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="539">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="540">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="541">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="542">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="543">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="544">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="545">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="546">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="547">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="548">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="549">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="550">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="551">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="552">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="553">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="554">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="555">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="556">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="557">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="558">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="559">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="560">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="561">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="562">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="563">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,186.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="564">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="565">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,209.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="566">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="567">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="568">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="569">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,211.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="570">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="571">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="572">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="573">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,233.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="574">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="575">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="576">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="577">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="578">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="579">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="580">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="581">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="582">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="583">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="584">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="585">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="586">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="587">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="588">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="589">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="590">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="591">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="592">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="593">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="594">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="595">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="596">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="597">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="598">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="599">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="600">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="601">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="602">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="603">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="604">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="605">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="606">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="607">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="608">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="609">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="610">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="611">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="612">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="613">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="614">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="615">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="616">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="617">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="618">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="619">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="620">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="621">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="622">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="623">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="624">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="625">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="626">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="627">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="628">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="629">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="630">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="631">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="632">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="633">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="634">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="635">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="636">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="637">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="638">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="639">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="640">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="641">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="642">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="643">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="644">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="645">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="646">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="647">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="648">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="649">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="650">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="651">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="652">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="653">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="654">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="655">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="656">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="657">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="658">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="659">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="660">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="661">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="662">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="663">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="664">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="665">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="666">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="667">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="668">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="669">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="670">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="671">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="672">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="673">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="674">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="675">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="676">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="677">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="678">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="679">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="680">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="681">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="682">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="683">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="684">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="685">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="686">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="687">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="688">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="689">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="690">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="691">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="692">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="693">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="694">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="695">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="696">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="697">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="698">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="699">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="700">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="701">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="702">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="703">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="704">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="705">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="706">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="707">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,246.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="708">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="709">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,269.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="710">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="711">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="712">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="713">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,271.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="714">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="715">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="716">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="717">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,293.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="718">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="719">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="720">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="721">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="722">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="723">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="724">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>29.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="725">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>6.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="726">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>16.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="727">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>19.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="728">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="729">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="730">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="731">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="732">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="733">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="734">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="735">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="736">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="737">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="738">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>53.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="739">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="740">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="741">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>31.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="742">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>43.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="743">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>40.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="744">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="745">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="746">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="747">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="748">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>89.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="749">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>66.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="750">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>76.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="751">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>79.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="752">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="753">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="754">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="755">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="756">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="757">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="758">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="759">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="760">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="761">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="762">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>113.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="763">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="764">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="765">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>91.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="766">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>103.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="767">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>100.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="768">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="769">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="770">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="771">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="772">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>149.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="773">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>126.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="774">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>136.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="775">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>139.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="776">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="777">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="778">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="779">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="780">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="781">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="782">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="783">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="784">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="785">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="786">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>173.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="787">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="788">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="789">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>151.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="790">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>163.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="791">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>160.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="792">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="793">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="794">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="795">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="796">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>209.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="797">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>186.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="798">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>196.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="799">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>199.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="800">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="801">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="802">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="803">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="804">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="805">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="806">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="807">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="808">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="809">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="810">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>233.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="811">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="812">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="813">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>211.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="814">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>223.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="815">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>220.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="816">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="817">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="818">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="819">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="820">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>269.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="821">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>246.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="822">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>256.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="823">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>259.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="824">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="825">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="826">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="827">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="828">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="829">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="830">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="831">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="832">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="833">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="834">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>293.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="835">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="836">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="837">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>271.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="838">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>283.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="839">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>280.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="840">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="841">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="842">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="843">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="844">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>329.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="845">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>306.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="846">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>316.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="847">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>319.250,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="848">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="849">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="850">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="851">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,306.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="852">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="853">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,329.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="854">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="855">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="856">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="857">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,331.000</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="858">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>353.500,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="859">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="860">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="861">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>331.000,353.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="862">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>343.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="863">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>340.750,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="864">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="865">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="866">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="867">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="868">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="869">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="870">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="871">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="872">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="873">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="874">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="875">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="876">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="877">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="878">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="879">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="880">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="881">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="882">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="883">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="884">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="885">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="886">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="887">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="888">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="889">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,-3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="890">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="891">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,3.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="892">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="893">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="894">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="895">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="896">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="897">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="898">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="899">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="900">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="901">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="902">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="903">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="904">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="905">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="906">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="907">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="908">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="909">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="910">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="911">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="912">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="913">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="914">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="915">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="916">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="917">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,56.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="918">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="919">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,63.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="920">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="921">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="922">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="923">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="924">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="925">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="926">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="927">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="928">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="929">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="930">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="931">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="932">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="933">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="934">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="935">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="936">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="937">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="938">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="939">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="940">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="941">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="942">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="943">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="944">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="945">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,116.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="946">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="947">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,123.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="948">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="949">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="950">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="951">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="952">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="953">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="954">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="955">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="956">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="957">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="958">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="959">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="960">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="961">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="962">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="963">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="964">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="965">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="966">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="967">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="968">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="969">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="970">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="971">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="972">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="973">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,176.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="974">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="975">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,183.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="976">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="977">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="978">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="979">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="980">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="981">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="982">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="983">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="984">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="985">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="986">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="987">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="988">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="989">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="990">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="991">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="992">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="993">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="994">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="995">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="996">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="997">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="998">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="999">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1000">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1001">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,236.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1002">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1003">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,243.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1004">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1005">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1006">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1007">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1008">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1009">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1010">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1011">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1012">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1013">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1014">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1015">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1016">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1017">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1018">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1019">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1020">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1021">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1022">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1023">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1024">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1025">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1026">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1027">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1028">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1029">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,296.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1030">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1031">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,303.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1032">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1033">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1034">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>3.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1035">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>-3.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1036">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1037">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1038">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>63.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1039">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>56.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1040">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1041">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1042">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>123.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1043">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>116.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1044">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1045">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1046">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>183.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1047">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>176.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1048">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1049">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1050">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>243.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1051">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>236.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1052">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1053">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1054">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>303.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1055">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>296.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1056">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1057">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,356.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1058">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>363.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="1059">
      <gml:pointProperty>
        <gml:Point>
          <gml:coordinates>356.500,363.500</gml:coordinates>
        </gml:Point>
      </gml:pointProperty>
    </gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="1060">
      <gml:directedNode orientation="-" xlink:href="#0"/>
      <gml:directedNode orientation="+" xlink:href="#1"/>
    </gml:Edge>
    <gml:Edge gml:id="1061">
      <gml:directedNode orientation="-" xlink:href="#1"/>
      <gml:directedNode orientation="+" xlink:href="#2"/>
    </gml:Edge>
    <gml:Edge gml:id="1062">
      <gml:directedNode orientation="-" xlink:href="#2"/>
      <gml:directedNode orientation="+" xlink:href="#3"/>
    </gml:Edge>
    <gml:Edge gml:id="1063">
      <gml:directedNode orientation="-" xlink:href="#3"/>
      <gml:directedNode orientation="+" xlink:href="#4"/>
    </gml:Edge>
    <gml:Edge gml:id="1064">
      <gml:directedNode orientation="-" xlink:href="#4"/>
      <gml:directedNode orientation="+" xlink:href="#5"/>
    </gml:Edge>
    <gml:Edge gml:id="1065">
      <gml:directedNode orientation="-" xlink:href="#5"/>
      <gml:directedNode orientation="+" xlink:href="#0"/>
    </gml:Edge>
    <gml:Edge gml:id="1066">
      <gml:directedNode orientation="-" xlink:href="#6"/>
      <gml:directedNode orientation="+" xlink:href="#7"/>
    </gml:Edge>
    <gml:Edge gml:id="1067">
      <gml:directedNode orientation="-" xlink:href="#7"/>
      <gml:directedNode orientation="+" xlink:href="#2"/>
    </gml:Edge>
    <gml:Edge gml:id="1068">
      <gml:directedNode orientation="-" xlink:href="#1"/>
      <gml:directedNode orientation="+" xlink:href="#6"/>
    </gml:Edge>
    <gml:Edge gml:id="1069">
      <gml:directedNode orientation="-" xlink:href="#8"/>
      <gml:directedNode orientation="+" xlink:href="#9"/>
    </gml:Edge>
    <gml:Edge gml:id="1070">
      <gml:directedNode orientation="-" xlink:href="#9"/>
      <gml:directedNode orientation="+" xlink:href="#10"/>
    </gml:Edge>
    <gml:Edge gml:id="1071">
      <gml:directedNode orientation="-" xlink:href="#10"/>
      <gml:directedNode orientation="+" xlink:href="#11"/>
    </gml:Edge>
    <gml:Edge gml:id="1072">
      <gml:directedNode orientation="-" xlink:href="#11"/>
      <gml:directedNode orientation="+" xlink:href="#12"/>
    </gml:Edge>
    <gml:Edge gml:id="1073">
      <gml:directedNode orientation="-" xlink:href="#12"/>
      <gml:directedNode orientation="+" xlink:href="#13"/>
    </gml:Edge>
    <gml:Edge gml:id="1074">
      <gml:directedNode orientation="-" xlink:href="#13"/>
      <gml:directedNode orientation="+" xlink:href="#8"/>
    </gml:Edge>
    <gml:Edge gml:id="1075">
      <gml:directedNode orientation="-" xlink:href="#14"/>
      <gml:directedNode orientation="+" xlink:href="#15"/>
    </gml:Edge>
    <gml:Edge gml:id="1076">
      <gml:directedNode orientation="-" xlink:href="#15"/>
      <gml:directedNode orientation="+" xlink:href="#10"/>
    </gml:Edge>
    <gml:Edge gml:id="1077">
      <gml:directedNode orientation="-" xlink:href="#9"/>
      <gml:directedNode orientation="+" xlink:href="#14"/>
    </gml:Edge>
    <gml:Edge gml:id="1078">
      <gml:directedNode orientation="-" xlink:href="#16"/>
      <gml:directedNode orientation="+" xlink:href="#17"/>
    </gml:Edge>
    <gml:Edge gml:id="1079">
      <gml:directedNode orientation="-" xlink:href="#17"/>
      <gml:directedNode orientation="+" xlink:href="#18"/>
    </gml:Edge>
    <gml:Edge gml:id="1080">
      <gml:directedNode orientation="-" xlink:href="#18"/>
      <gml:directedNode orientation="+" xlink:href="#19"/>
    </gml:Edge>
    <gml:Edge gml:id="1081">
      <gml:directedNode orientation="-" xlink:href="#19"/>
      <gml:directedNode orientation="+" xlink:href="#20"/>
    </gml:Edge>
    <gml:Edge gml:id="1082">
      <gml:directedNode orientation="-" xlink:href="#20"/>
      <gml:directedNode orientation="+" xlink:href="#21"/>
    </gml:Edge>
    <gml:Edge gml:id="1083">
      <gml:directedNode orientation="-" xlink:href="#21"/>
      <gml:directedNode orientation="+" xlink:href="#16"/>
    </gml:Edge>
    <gml:Edge gml:id="1084">
      <gml:directedNode orientation="-" xlink:href="#19"/>
      <gml:directedNode orientation="+" xlink:href="#22"/>
    </gml:Edge>
    <gml:Edge gml:id="1085">
      <gml:directedNode orientation="-" xlink:href="#22"/>
      <gml:directedNode orientation="+" xlink:href="#23"/>
    </gml:Edge>
    <gml:Edge gml:id="1086">
      <gml:directedNode orientation="-" xlink:href="#23"/>
      <gml:directedNode orientation="+" xlink:href="#20"/>
    </gml:Edge>
    <gml:Edge gml:id="1087">
      <gml:directedNode orientation="-" xlink:href="#24"/>
      <gml:directedNode orientation="+" xlink:href="#25"/>
    </gml:Edge>
    <gml:Edge gml:id="1088">
      <gml:directedNode orientation="-" xlink:href="#25"/>
      <gml:directedNode orientation="+" xlink:href="#26"/>
    </gml:Edge>
    <gml:Edge gml:id="1089">
      <gml:directedNode orientation="-" xlink:href="#26"/>
      <gml:directedNode orientation="+" xlink:href="#27"/>
    </gml:Edge>
    <gml:Edge gml:id="1090">
      <gml:directedNode orientation="-" xlink:href="#27"/>
      <gml:directedNode orientation="+" xlink:href="#28"/>
    </gml:Edge>
    <gml:Edge gml:id="1091">
      <gml:directedNode orientation="-" xlink:href="#28"/>
      <gml:directedNode orientation="+" xlink:href="#29"/>
    </gml:Edge>
    <gml:Edge gml:id="1092">
      <gml:directedNode orientation="-" xlink:href="#29"/>
      <gml:directedNode orientation="+" xlink:href="#24"/>
    </gml:Edge>
    <gml:Edge gml:id="1093">
      <gml:directedNode orientation="-" xlink:href="#30"/>
      <gml:directedNode orientation="+" xlink:href="#31"/>
    </gml:Edge>
    <gml:Edge gml:id="1094">
      <gml:directedNode orientation="-" xlink:href="#31"/>
      <gml:directedNode orientation="+" xlink:href="#26"/>
    </gml:Edge>
    <gml:Edge gml:id="1095">
      <gml:directedNode orientation="-" xlink:href="#25"/>
      <gml:directedNode orientation="+" xlink:href="#30"/>
    </gml:Edge>
    <gml:Edge gml:id="1096">
      <gml:directedNode orientation="-" xlink:href="#32"/>
      <gml:directedNode orientation="+" xlink:href="#33"/>
    </gml:Edge>
    <gml:Edge gml:id="1097">
      <gml:directedNode orientation="-" xlink:href="#33"/>
      <gml:directedNode orientation="+" xlink:href="#34"/>
    </gml:Edge>
    <gml:Edge gml:id="1098">
      <gml:directedNode orientation="-" xlink:href="#34"/>
      <gml:directedNode orientation="+" xlink:href="#35"/>
    </gml:Edge>
    <gml:Edge gml:id="1099">
      <gml:directedNode orientation="-" xlink:href="#35"/>
      <gml:directedNode orientation="+" xlink:href="#36"/>
    </gml:Edge>
    <gml:Edge gml:id="1100">
      <gml:directedNode orientation="-" xlink:href="#36"/>
      <gml:directedNode orientation="+" xlink:href="#37"/>
    </gml:Edge>
    <gml:Edge gml:id="1101">
      <gml:directedNode orientation="-" xlink:href="#37"/>
      <gml:directedNode orientation="+" xlink:href="#32"/>
    </gml:Edge>
    <gml:Edge gml:id="1102">
      <gml:directedNode orientation="-" xlink:href="#38"/>
      <gml:directedNode orientation="+" xlink:href="#39"/>
    </gml:Edge>
    <gml:Edge gml:id="1103">
      <gml:directedNode orientation="-" xlink:href="#39"/>
      <gml:directedNode orientation="+" xlink:href="#34"/>
    </gml:Edge>
    <gml:Edge gml:id="1104">
      <gml:directedNode orientation="-" xlink:href="#33"/>
      <gml:directedNode orientation="+" xlink:href="#38"/>
    </gml:Edge>
    <gml:Edge gml:id="1105">
      <gml:directedNode orientation="-" xlink:href="#40"/>
      <gml:directedNode orientation="+" xlink:href="#41"/>
    </gml:Edge>
    <gml:Edge gml:id="1106">
      <gml:directedNode orientation="-" xlink:href="#41"/>
      <gml:directedNode orientation="+" xlink:href="#42"/>
    </gml:Edge>
    <gml:Edge gml:id="1107">
      <gml:directedNode orientation="-" xlink:href="#42"/>
      <gml:directedNode orientation="+" xlink:href="#43"/>
    </gml:Edge>
    <gml:Edge gml:id="1108">
      <gml:directedNode orientation="-" xlink:href="#43"/>
      <gml:directedNode orientation="+" xlink:href="#44"/>
    </gml:Edge>
    <gml:Edge gml:id="1109">
      <gml:directedNode orientation="-" xlink:href="#44"/>
      <gml:directedNode orientation="+" xlink:href="#45"/>
    </gml:Edge>
    <gml:Edge gml:id="1110">
      <gml:directedNode orientation="-" xlink:href="#45"/>
      <gml:directedNode orientation="+" xlink:href="#40"/>
    </gml:Edge>
    <gml:Edge gml:id="1111">
      <gml:directedNode orientation="-" xlink:href="#43"/>
      <gml:directedNode orientation="+" xlink:href="#46"/>
    </gml:Edge>
    <gml:Edge gml:id="1112">
      <gml:directedNode orientation="-" xlink:href="#46"/>
      <gml:directedNode orientation="+" xlink:href="#47"/>
    </gml:Edge>
    <gml:Edge gml:id="1113">
      <gml:directedNode orientation="-" xlink:href="#47"/>
      <gml:directedNode orientation="+" xlink:href="#44"/>
    </gml:Edge>
    <gml:Edge gml:id="1114">
      <gml:directedNode orientation="-" xlink:href="#48"/>
      <gml:directedNode orientation="+" xlink:href="#49"/>
    </gml:Edge>
    <gml:Edge gml:id="1115">
      <gml:directedNode orientation="-" xlink:href="#49"/>
      <gml:directedNode orientation="+" xlink:href="#50"/>
    </gml:Edge>
    <gml:Edge gml:id="1116">
      <gml:directedNode orientation="-" xlink:href="#50"/>
      <gml:directedNode orientation="+" xlink:href="#51"/>
    </gml:Edge>
    <gml:Edge gml:id="1117">
      <gml:directedNode orientation="-" xlink:href="#51"/>
      <gml:directedNode orientation="+" xlink:href="#52"/>
    </gml:Edge>
    <gml:Edge gml:id="1118">
      <gml:directedNode orientation="-" xlink:href="#52"/>
      <gml:directedNode orientation="+" xlink:href="#53"/>
    </gml:Edge>
    <gml:Edge gml:id="1119">
      <gml:directedNode orientation="-" xlink:href="#53"/>
      <gml:directedNode orientation="+" xlink:href="#48"/>
    </gml:Edge>
    <gml:Edge gml:id="1120">
      <gml:directedNode orientation="-" xlink:href="#54"/>
      <gml:directedNode orientation="+" xlink:href="#55"/>
    </gml:Edge>
    <gml:Edge gml:id="1121">
      <gml:directedNode orientation="-" xlink:href="#55"/>
      <gml:directedNode orientation="+" xlink:href="#50"/>
    </gml:Edge>
    <gml:Edge gml:id="1122">
      <gml:directedNode orientation="-" xlink:href="#49"/>
      <gml:directedNode orientation="+" xlink:href="#54"/>
    </gml:Edge>
    <gml:Edge gml:id="1123">
      <gml:directedNode orientation="-" xlink:href="#56"/>
      <gml:directedNode orientation="+" xlink:href="#57"/>
    </gml:Edge>
    <gml:Edge gml:id="1124">
      <gml:directedNode orientation="-" xlink:href="#57"/>
      <gml:directedNode orientation="+" xlink:href="#58"/>
    </gml:Edge>
    <gml:Edge gml:id="1125">
      <gml:directedNode orientation="-" xlink:href="#58"/>
      <gml:directedNode orientation="+" xlink:href="#59"/>
    </gml:Edge>
    <gml:Edge gml:id="1126">
      <gml:directedNode orientation="-" xlink:href="#59"/>
      <gml:directedNode orientation="+" xlink:href="#60"/>
    </gml:Edge>
    <gml:Edge gml:id="1127">
      <gml:directedNode orientation="-" xlink:href="#60"/>
      <gml:directedNode orientation="+" xlink:href="#61"/>
    </gml:Edge>
    <gml:Edge gml:id="1128">
      <gml:directedNode orientation="-" xlink:href="#61"/>
      <gml:directedNode orientation="+" xlink:href="#56"/>
    </gml:Edge>
    <gml:Edge gml:id="1129">
      <gml:directedNode orientation="-" xlink:href="#62"/>
      <gml:directedNode orientation="+" xlink:href="#63"/>
    </gml:Edge>
    <gml:Edge gml:id="1130">
      <gml:directedNode orientation="-" xlink:href="#63"/>
      <gml:directedNode orientation="+" xlink:href="#58"/>
    </gml:Edge>
    <gml:Edge gml:id="1131">
      <gml:directedNode orientation="-" xlink:href="#57"/>
      <gml:directedNode orientation="+" xlink:href="#62"/>
    </gml:Edge>
    <gml:Edge gml:id="1132">
      <gml:directedNode orientation="-" xlink:href="#64"/>
      <gml:directedNode orientation="+" xlink:href="#65"/>
    </gml:Edge>
    <gml:Edge gml:id="1133">
      <gml:directedNode orientation="-" xlink:href="#65"/>
      <gml:directedNode orientation="+" xlink:href="#66"/>
    </gml:Edge>
    <gml:Edge gml:id="1134">
      <gml:directedNode orientation="-" xlink:href="#66"/>
      <gml:directedNode orientation="+" xlink:href="#67"/>
    </gml:Edge>
    <gml:Edge gml:id="1135">
      <gml:directedNode orientation="-" xlink:href="#67"/>
      <gml:directedNode orientation="+" xlink:href="#68"/>
    </gml:Edge>
    <gml:Edge gml:id="1136">
      <gml:directedNode orientation="-" xlink:href="#68"/>
      <gml:directedNode orientation="+" xlink:href="#69"/>
    </gml:Edge>
    <gml:Edge gml:id="1137">
      <gml:directedNode orientation="-" xlink:href="#69"/>
      <gml:directedNode orientation="+" xlink:href="#64"/>
    </gml:Edge>
    <gml:Edge gml:id="1138">
      <gml:directedNode orientation="-" xlink:href="#67"/>
      <gml:directedNode orientation="+" xlink:href="#70"/>
    </gml:Edge>
    <gml:Edge gml:id="1139">
      <gml:directedNode orientation="-" xlink:href="#70"/>
      <gml:directedNode orientation="+" xlink:href="#71"/>
    </gml:Edge>
    <gml:Edge gml:id="1140">
      <gml:directedNode orientation="-" xlink:href="#71"/>
      <gml:directedNode orientation="+" xlink:href="#68"/>
    </gml:Edge>
    <gml:Edge gml:id="1141">
      <gml:directedNode orientation="-" xlink:href="#72"/>
      <gml:directedNode orientation="+" xlink:href="#73"/>
    </gml:Edge>
    <gml:Edge gml:id="1142">
      <gml:directedNode orientation="-" xlink:href="#73"/>
      <gml:directedNode orientation="+" xlink:href="#74"/>
    </gml:Edge>
    <gml:Edge gml:id="1143">
      <gml:directedNode orientation="-" xlink:href="#74"/>
      <gml:directedNode orientation="+" xlink:href="#75"/>
    </gml:Edge>
    <gml:Edge gml:id="1144">
      <gml:directedNode orientation="-" xlink:href="#75"/>
      <gml:directedNode orientation="+" xlink:href="#76"/>
    </gml:Edge>
    <gml:Edge gml:id="1145">
      <gml:directedNode orientation="-" xlink:href="#76"/>
      <gml:directedNode orientation="+" xlink:href="#77"/>
    </gml:Edge>
    <gml:Edge gml:id="1146">
      <gml:directedNode orientation="-" xlink:href="#77"/>
      <gml:directedNode orientation="+" xlink:href="#72"/>
    </gml:Edge>
    <gml:Edge gml:id="1147">
      <gml:directedNode orientation="-" xlink:href="#78"/>
      <gml:directedNode orientation="+" xlink:href="#79"/>
    </gml:Edge>
    <gml:Edge gml:id="1148">
      <gml:directedNode orientation="-" xlink:href="#79"/>
      <gml:directedNode orientation="+" xlink:href="#74"/>
    </gml:Edge>
    <gml:Edge gml:id="1149">
      <gml:directedNode orientation="-" xlink:href="#73"/>
      <gml:directedNode orientation="+" xlink:href="#78"/>
    </gml:Edge>
    <gml:Edge gml:id="1150">
      <gml:directedNode orientation="-" xlink:href="#80"/>
      <gml:directedNode orientation="+" xlink:href="#81"/>
    </gml:Edge>
    <gml:Edge gml:id="1151">
      <gml:directedNode orientation="-" xlink:href="#81"/>
      <gml:directedNode orientation="+" xlink:href="#82"/>
    </gml:Edge>
    <gml:Edge gml:id="1152">
      <gml:directedNode orientation="-" xlink:href="#82"/>
      <gml:directedNode orientation="+" xlink:href="#83"/>
    </gml:Edge>
    <gml:Edge gml:id="1153">
      <gml:directedNode orientation="-" xlink:href="#83"/>
      <gml:directedNode orientation="+" xlink:href="#84"/>
    </gml:Edge>
    <gml:Edge gml:id="1154">
      <gml:directedNode orientation="-" xlink:href="#84"/>
      <gml:directedNode orientation="+" xlink:href="#85"/>
    </gml:Edge>
    <gml:Edge gml:id="1155">
      <gml:directedNode orientation="-" xlink:href="#85"/>
      <gml:directedNode orientation="+" xlink:href="#80"/>
    </gml:Edge>
    <gml:Edge gml:id="1156">
      <gml:directedNode orientation="-" xlink:href="#86"/>
      <gml:directedNode orientation="+" xlink:href="#87"/>
    </gml:Edge>
    <gml:Edge gml:id="1157">
      <gml:directedNode orientation="-" xlink:href="#87"/>
      <gml:directedNode orientation="+" xlink:href="#82"/>
    </gml:Edge>
    <gml:Edge gml:id="1158">
      <gml:directedNode orientation="-" xlink:href="#81"/>
      <gml:directedNode orientation="+" xlink:href="#86"/>
    </gml:Edge>
    <gml:Edge gml:id="1159">
      <gml:directedNode orientation="-" xlink:href="#88"/>
      <gml:directedNode orientation="+" xlink:href="#89"/>
    </gml:Edge>
    <gml:Edge gml:id="1160">
      <gml:directedNode orientation="-" xlink:href="#89"/>
      <gml:directedNode orientation="+" xlink:href="#90"/>
    </gml:Edge>
    <gml:Edge gml:id="1161">
      <gml:directedNode orientation="-" xlink:href="#90"/>
      <gml:directedNode orientation="+" xlink:href="#91"/>
    </gml:Edge>
    <gml:Edge gml:id="1162">
      <gml:directedNode orientation="-" xlink:href="#91"/>
      <gml:directedNode orientation="+" xlink:href="#92"/>
    </gml:Edge>
    <gml:Edge gml:id="1163">
      <gml:directedNode orientation="-" xlink:href="#92"/>
      <gml:directedNode orientation="+" xlink:href="#93"/>
    </gml:Edge>
    <gml:Edge gml:id="1164">
      <gml:directedNode orientation="-" xlink:href="#93"/>
      <gml:directedNode orientation="+" xlink:href="#88"/>
    </gml:Edge>
    <gml:Edge gml:id="1165">
      <gml:directedNode orientation="-" xlink:href="#91"/>
      <gml:directedNode orientation="+" xlink:href="#94"/>
    </gml:Edge>
    <gml:Edge gml:id="1166">
      <gml:directedNode orientation="-" xlink:href="#94"/>
      <gml:directedNode orientation="+" xlink:href="#95"/>
    </gml:Edge>
    <gml:Edge gml:id="1167">
      <gml:directedNode orientation="-" xlink:href="#95"/>
      <gml:directedNode orientation="+" xlink:href="#92"/>
    </gml:Edge>
    <gml:Edge gml:id="1168">
      <gml:directedNode orientation="-" xlink:href="#96"/>
      <gml:directedNode orientation="+" xlink:href="#97"/>
    </gml:Edge>
    <gml:Edge gml:id="1169">
      <gml:directedNode orientation="-" xlink:href="#97"/>
      <gml:directedNode orientation="+" xlink:href="#98"/>
    </gml:Edge>
    <gml:Edge gml:id="1170">
      <gml:directedNode orientation="-" xlink:href="#98"/>
      <gml:directedNode orientation="+" xlink:href="#99"/>
    </gml:Edge>
    <gml:Edge gml:id="1171">
      <gml:directedNode orientation="-" xlink:href="#99"/>
      <gml:directedNode orientation="+" xlink:href="#100"/>
    </gml:Edge>
    <gml:Edge gml:id="1172">
      <gml:directedNode orientation="-" xlink:href="#100"/>
      <gml:directedNode orientation="+" xlink:href="#101"/>
    </gml:Edge>
    <gml:Edge gml:id="1173">
      <gml:directedNode orientation="-" xlink:href="#101"/>
      <gml:directedNode orientation="+" xlink:href="#96"/>
    </gml:Edge>
    <gml:Edge gml:id="1174">
      <gml:directedNode orientation="-" xlink:href="#102"/>
      <gml:directedNode orientation="+" xlink:href="#103"/>
    </gml:Edge>
    <gml:Edge gml:id="1175">
      <gml:directedNode orientation="-" xlink:href="#103"/>
      <gml:directedNode orientation="+" xlink:href="#98"/>
    </gml:Edge>
    <gml:Edge gml:id="1176">
      <gml:directedNode orientation="-" xlink:href="#97"/>
      <gml:directedNode orientation="+" xlink:href="#102"/>
    </gml:Edge>
    <gml:Edge gml:id="1177">
      <gml:directedNode orientation="-" xlink:href="#104"/>
      <gml:directedNode orientation="+" xlink:href="#105"/>
    </gml:Edge>
    <gml:Edge gml:id="1178">
      <gml:directedNode orientation="-" xlink:href="#105"/>
      <gml:directedNode orientation="+" xlink:href="#106"/>
    </gml:Edge>
    <gml:Edge gml:id="1179">
      <gml:directedNode orientation="-" xlink:href="#106"/>
      <gml:directedNode orientation="+" xlink:href="#107"/>
    </gml:Edge>
    <gml:Edge gml:id="1180">
      <gml:directedNode orientation="-" xlink:href="#107"/>
      <gml:directedNode orientation="+" xlink:href="#108"/>
    </gml:Edge>
    <gml:Edge gml:id="1181">
      <gml:directedNode orientation="-" xlink:href="#108"/>
      <gml:directedNode orientation="+" xlink:href="#109"/>
    </gml:Edge>
    <gml:Edge gml:id="1182">
      <gml:directedNode orientation="-" xlink:href="#109"/>
      <gml:directedNode orientation="+" xlink:href="#104"/>
    </gml:Edge>
    <gml:Edge gml:id="1183">
      <gml:directedNode orientation="-" xlink:href="#110"/>
      <gml:directedNode orientation="+" xlink:href="#111"/>
    </gml:Edge>
    <gml:Edge gml:id="1184">
      <gml:directedNode orientation="-" xlink:href="#111"/>
      <gml:directedNode orientation="+" xlink:href="#106"/>
    </gml:Edge>
    <gml:Edge gml:id="1185">
      <gml:directedNode orientation="-" xlink:href="#105"/>
      <gml:directedNode orientation="+" xlink:href="#110"/>
    </gml:Edge>
    <gml:Edge gml:id="1186">
      <gml:directedNode orientation="-" xlink:href="#112"/>
      <gml:directedNode orientation="+" xlink:href="#113"/>
    </gml:Edge>
    <gml:Edge gml:id="1187">
      <gml:directedNode orientation="-" xlink:href="#113"/>
      <gml:directedNode orientation="+" xlink:href="#114"/>
    </gml:Edge>
    <gml:Edge gml:id="1188">
      <gml:directedNode orientation="-" xlink:href="#114"/>
      <gml:directedNode orientation="+" xlink:href="#115"/>
    </gml:Edge>
    <gml:Edge gml:id="1189">
      <gml:directedNode orientation="-" xlink:href="#115"/>
      <gml:directedNode orientation="+" xlink:href="#116"/>
    </gml:Edge>
    <gml:Edge gml:id="1190">
      <gml:directedNode orientation="-" xlink:href="#116"/>
      <gml:directedNode orientation="+" xlink:href="#117"/>
    </gml:Edge>
    <gml:Edge gml:id="1191">
      <gml:directedNode orientation="-" xlink:href="#117"/>
      <gml:directedNode orientation="+" xlink:href="#112"/>
    </gml:Edge>
    <gml:Edge gml:id="1192">
      <gml:directedNode orientation="-" xlink:href="#115"/>
      <gml:directedNode orientation="+" xlink:href="#118"/>
    </gml:Edge>
    <gml:Edge gml:id="1193">
      <gml:directedNode orientation="-" xlink:href="#118"/>
      <gml:directedNode orientation="+" xlink:href="#119"/>
    </gml:Edge>
    <gml:Edge gml:id="1194">
      <gml:directedNode orientation="-" xlink:href="#119"/>
      <gml:directedNode orientation="+" xlink:href="#116"/>
    </gml:Edge>
    <gml:Edge gml:id="1195">
      <gml:directedNode orientation="-" xlink:href="#120"/>
      <gml:directedNode orientation="+" xlink:href="#121"/>
    </gml:Edge>
    <gml:Edge gml:id="1196">
      <gml:directedNode orientation="-" xlink:href="#121"/>
      <gml:directedNode orientation="+" xlink:href="#122"/>
    </gml:Edge>
    <gml:Edge gml:id="1197">
      <gml:directedNode orientation="-" xlink:href="#122"/>
      <gml:directedNode orientation="+" xlink:href="#123"/>
    </gml:Edge>
    <gml:Edge gml:id="1198">
      <gml:directedNode orientation="-" xlink:href="#123"/>
      <gml:directedNode orientation="+" xlink:href="#124"/>
    </gml:Edge>
    <gml:Edge gml:id="1199">
      <gml:directedNode orientation="-" xlink:href="#124"/>
      <gml:directedNode orientation="+" xlink:href="#125"/>
    </gml:Edge>
    <gml:Edge gml:id="1200">
      <gml:directedNode orientation="-" xlink:href="#125"/>
      <gml:directedNode orientation="+" xlink:href="#120"/>
    </gml:Edge>
    <gml:Edge gml:id="1201">
      <gml:directedNode orientation="-" xlink:href="#126"/>
      <gml:directedNode orientation="+" xlink:href="#127"/>
    </gml:Edge>
    <gml:Edge gml:id="1202">
      <gml:directedNode orientation="-" xlink:href="#127"/>
      <gml:directedNode orientation="+" xlink:href="#122"/>
    </gml:Edge>
    <gml:Edge gml:id="1203">
      <gml:directedNode orientation="-" xlink:href="#121"/>
      <gml:directedNode orientation="+" xlink:href="#126"/>
    </gml:Edge>
    <gml:Edge gml:id="1204">
      <gml:directedNode orientation="-" xlink:href="#128"/>
      <gml:directedNode orientation="+" xlink:href="#129"/>
    </gml:Edge>
    <gml:Edge gml:id="1205">
      <gml:directedNode orientation="-" xlink:href="#129"/>
      <gml:directedNode orientation="+" xlink:href="#130"/>
    </gml:Edge>
    <gml:Edge gml:id="1206">
      <gml:directedNode orientation="-" xlink:href="#130"/>
      <gml:directedNode orientation="+" xlink:href="#131"/>
    </gml:Edge>
    <gml:Edge gml:id="1207">
      <gml:directedNode orientation="-" xlink:href="#131"/>
      <gml:directedNode orientation="+" xlink:href="#132"/>
    </gml:Edge>
    <gml:Edge gml:id="1208">
      <gml:directedNode orientation="-" xlink:href="#132"/>
      <gml:directedNode orientation="+" xlink:href="#133"/>
    </gml:Edge>
    <gml:Edge gml:id="1209">
      <gml:directedNode orientation="-" xlink:href="#133"/>
      <gml:directedNode orientation="+" xlink:href="#128"/>
    </gml:Edge>
    <gml:Edge gml:id="1210">
      <gml:directedNode orientation="-" xlink:href="#134"/>
      <gml:directedNode orientation="+" xlink:href="#135"/>
    </gml:Edge>
    <gml:Edge gml:id="1211">
      <gml:directedNode orientation="-" xlink:href="#135"/>
      <gml:directedNode orientation="+" xlink:href="#130"/>
    </gml:Edge>
    <gml:Edge gml:id="1212">
      <gml:directedNode orientation="-" xlink:href="#129"/>
      <gml:directedNode orientation="+" xlink:href="#134"/>
    </gml:Edge>
    <gml:Edge gml:id="1213">
      <gml:directedNode orientation="-" xlink:href="#136"/>
      <gml:directedNode orientation="+" xlink:href="#137"/>
    </gml:Edge>
    <gml:Edge gml:id="1214">
      <gml:directedNode orientation="-" xlink:href="#137"/>
      <gml:directedNode orientation="+" xlink:href="#138"/>
    </gml:Edge>
    <gml:Edge gml:id="1215">
      <gml:directedNode orientation="-" xlink:href="#138"/>
      <gml:directedNode orientation="+" xlink:href="#139"/>
    </gml:Edge>
    <gml:Edge gml:id="1216">
      <gml:directedNode orientation="-" xlink:href="#139"/>
      <gml:directedNode orientation="+" xlink:href="#140"/>
    </gml:Edge>
    <gml:Edge gml:id="1217">
      <gml:directedNode orientation="-" xlink:href="#140"/>
      <gml:directedNode orientation="+" xlink:href="#141"/>
    </gml:Edge>
    <gml:Edge gml:id="1218">
      <gml:directedNode orientation="-" xlink:href="#141"/>
      <gml:directedNode orientation="+" xlink:href="#136"/>
    </gml:Edge>
    <gml:Edge gml:id="1219">
      <gml:directedNode orientation="-" xlink:href="#139"/>
      <gml:directedNode orientation="+" xlink:href="#142"/>
    </gml:Edge>
    <gml:Edge gml:id="1220">
      <gml:directedNode orientation="-" xlink:href="#142"/>
      <gml:directedNode orientation="+" xlink:href="#143"/>
    </gml:Edge>
    <gml:Edge gml:id="1221">
      <gml:directedNode orientation="-" xlink:href="#143"/>
      <gml:directedNode orientation="+" xlink:href="#140"/>
    </gml:Edge>
    <gml:Edge gml:id="1222">
      <gml:directedNode orientation="-" xlink:href="#144"/>
      <gml:directedNode orientation="+" xlink:href="#145"/>
    </gml:Edge>
    <gml:Edge gml:id="1223">
      <gml:directedNode orientation="-" xlink:href="#145"/>
      <gml:directedNode orientation="+" xlink:href="#146"/>
    </gml:Edge>
    <gml:Edge gml:id="1224">
      <gml:directedNode orientation="-" xlink:href="#146"/>
      <gml:directedNode orientation="+" xlink:href="#147"/>
    </gml:Edge>
    <gml:Edge gml:id="1225">
      <gml:directedNode orientation="-" xlink:href="#147"/>
      <gml:directedNode orientation="+" xlink:href="#148"/>
    </gml:Edge>
    <gml:Edge gml:id="1226">
      <gml:directedNode orientation="-" xlink:href="#148"/>
      <gml:directedNode orientation="+" xlink:href="#149"/>
    </gml:Edge>
    <gml:Edge gml:id="1227">
      <gml:directedNode orientation="-" xlink:href="#149"/>
      <gml:directedNode orientation="+" xlink:href="#144"/>
    </gml:Edge>
    <gml:Edge gml:id="1228">
      <gml:directedNode orientation="-" xlink:href="#150"/>
      <gml:directedNode orientation="+" xlink:href="#151"/>
    </gml:Edge>
    <gml:Edge gml:id="1229">
      <gml:directedNode orientation="-" xlink:href="#151"/>
      <gml:directedNode orientation="+" xlink:href="#146"/>
    </gml:Edge>
    <gml:Edge gml:id="1230">
      <gml:directedNode orientation="-" xlink:href="#145"/>
      <gml:directedNode orientation="+" xlink:href="#150"/>
    </gml:Edge>
    <gml:Edge gml:id="1231">
      <gml:directedNode orientation="-" xlink:href="#152"/>
      <gml:directedNode orientation="+" xlink:href="#153"/>
    </gml:Edge>
    <gml:Edge gml:id="1232">
      <gml:directedNode orientation="-" xlink:href="#153"/>
      <gml:directedNode orientation="+" xlink:href="#154"/>
    </gml:Edge>
    <gml:Edge gml:id="1233">
      <gml:directedNode orientation="-" xlink:href="#154"/>
      <gml:directedNode orientation="+" xlink:href="#155"/>
    </gml:Edge>
    <gml:Edge gml:id="1234">
      <gml:directedNode orientation="-" xlink:href="#155"/>
      <gml:directedNode orientation="+" xlink:href="#156"/>
    </gml:Edge>
    <gml:Edge gml:id="1235">
      <gml:directedNode orientation="-" xlink:href="#156"/>
      <gml:directedNode orientation="+" xlink:href="#157"/>
    </gml:Edge>
    <gml:Edge gml:id="1236">
      <gml:directedNode orientation="-" xlink:href="#157"/>
      <gml:directedNode orientation="+" xlink:href="#152"/>
    </gml:Edge>
    <gml:Edge gml:id="1237">
      <gml:directedNode orientation="-" xlink:href="#158"/>
      <gml:directedNode orientation="+" xlink:href="#159"/>
    </gml:Edge>
    <gml:Edge gml:id="1238">
      <gml:directedNode orientation="-" xlink:href="#159"/>
      <gml:directedNode orientation="+" xlink:href="#154"/>
    </gml:Edge>
    <gml:Edge gml:id="1239">
      <gml:directedNode orientation="-" xlink:href="#153"/>
      <gml:directedNode orientation="+" xlink:href="#158"/>
    </gml:Edge>
    <gml:Edge gml:id="1240">
      <gml:directedNode orientation="-" xlink:href="#160"/>
      <gml:directedNode orientation="+" xlink:href="#161"/>
    </gml:Edge>
    <gml:Edge gml:id="1241">
      <gml:directedNode orientation="-" xlink:href="#161"/>
      <gml:directedNode orientation="+" xlink:href="#162"/>
    </gml:Edge>
    <gml:Edge gml:id="1242">
      <gml:directedNode orientation="-" xlink:href="#162"/>
      <gml:directedNode orientation="+" xlink:href="#163"/>
    </gml:Edge>
    <gml:Edge gml:id="1243">
      <gml:directedNode orientation="-" xlink:href="#163"/>
      <gml:directedNode orientation="+" xlink:href="#164"/>
    </gml:Edge>
    <gml:Edge gml:id="1244">
      <gml:directedNode orientation="-" xlink:href="#164"/>
      <gml:directedNode orientation="+" xlink:href="#165"/>
    </gml:Edge>
    <gml:Edge gml:id="1245">
      <gml:directedNode orientation="-" xlink:href="#165"/>
      <gml:directedNode orientation="+" xlink:href="#160"/>
    </gml:Edge>
    <gml:Edge gml:id="1246">
      <gml:directedNode orientation="-" xlink:href="#163"/>
      <gml:directedNode orientation="+" xlink:href="#166"/>
    </gml:Edge>
    <gml:Edge gml:id="1247">
      <gml:directedNode orientation="-" xlink:href="#166"/>
      <gml:directedNode orientation="+" xlink:href="#167"/>
    </gml:Edge>
    <gml:Edge gml:id="1248">
      <gml:directedNode orientation="-" xlink:href="#167"/>
      <gml:directedNode orientation="+" xlink:href="#164"/>
    </gml:Edge>
    <gml:Edge gml:id="1249">
      <gml:directedNode orientation="-" xlink:href="#168"/>
      <gml:directedNode orientation="+" xlink:href="#169"/>
    </gml:Edge>
    <gml:Edge gml:id="1250">
      <gml:directedNode orientation="-" xlink:href="#169"/>
      <gml:directedNode orientation="+" xlink:href="#170"/>
    </gml:Edge>
    <gml:Edge gml:id="1251">
      <gml:directedNode orientation="-" xlink:href="#170"/>
      <gml:directedNode orientation="+" xlink:href="#171"/>
    </gml:Edge>
    <gml:Edge gml:id="1252">
      <gml:directedNode orientation="-" xlink:href="#171"/>
      <gml:directedNode orientation="+" xlink:href="#172"/>
    </gml:Edge>
    <gml:Edge gml:id="1253">
      <gml:directedNode orientation="-" xlink:href="#172"/>
      <gml:directedNode orientation="+" xlink:href="#173"/>
    </gml:Edge>
    <gml:Edge gml:id="1254">
      <gml:directedNode orientation="-" xlink:href="#173"/>
      <gml:directedNode orientation="+" xlink:href="#168"/>
    </gml:Edge>
    <gml:Edge gml:id="1255">
      <gml:directedNode orientation="-" xlink:href="#174"/>
      <gml:directedNode orientation="+" xlink:href="#175"/>
    </gml:Edge>
    <gml:Edge gml:id="1256">
      <gml:directedNode orientation="-" xlink:href="#175"/>
      <gml:directedNode orientation="+" xlink:href="#170"/>
    </gml:Edge>
    <gml:Edge gml:id="1257">
      <gml:directedNode orientation="-" xlink:href="#169"/>
      <gml:directedNode orientation="+" xlink:href="#174"/>
    </gml:Edge>
    <gml:Edge gml:id="1258">
      <gml:directedNode orientation="-" xlink:href="#176"/>
      <gml:directedNode orientation="+" xlink:href="#177"/>
    </gml:Edge>
    <gml:Edge gml:id="1259">
      <gml:directedNode orientation="-" xlink:href="#177"/>
      <gml:directedNode orientation="+" xlink:href="#178"/>
    </gml:Edge>
    <gml:Edge gml:id="1260">
      <gml:directedNode orientation="-" xlink:href="#178"/>
      <gml:directedNode orientation="+" xlink:href="#179"/>
    </gml:Edge>
    <gml:Edge gml:id="1261">
      <gml:directedNode orientation="-" xlink:href="#179"/>
      <gml:directedNode orientation="+" xlink:href="#180"/>
    </gml:Edge>
    <gml:Edge gml:id="1262">
      <gml:directedNode orientation="-" xlink:href="#180"/>
      <gml:directedNode orientation="+" xlink:href="#181"/>
    </gml:Edge>
    <gml:Edge gml:id="1263">
      <gml:directedNode orientation="-" xlink:href="#181"/>
      <gml:directedNode orientation="+" xlink:href="#176"/>
    </gml:Edge>
    <gml:Edge gml:id="1264">
      <gml:directedNode orientation="-" xlink:href="#182"/>
      <gml:directedNode orientation="+" xlink:href="#183"/>
    </gml:Edge>
    <gml:Edge gml:id="1265">
      <gml:directedNode orientation="-" xlink:href="#183"/>
      <gml:directedNode orientation="+" xlink:href="#178"/>
    </gml:Edge>
    <gml:Edge gml:id="1266">
      <gml:directedNode orientation="-" xlink:href="#177"/>
      <gml:directedNode orientation="+" xlink:href="#182"/>
    </gml:Edge>
    <gml:Edge gml:id="1267">
      <gml:directedNode orientation="-" xlink:href="#184"/>
      <gml:directedNode orientation="+" xlink:href="#185"/>
    </gml:Edge>
    <gml:Edge gml:id="1268">
      <gml:directedNode orientation="-" xlink:href="#185"/>
      <gml:directedNode orientation="+" xlink:href="#186"/>
    </gml:Edge>
    <gml:Edge gml:id="1269">
      <gml:directedNode orientation="-" xlink:href="#186"/>
      <gml:directedNode orientation="+" xlink:href="#187"/>
    </gml:Edge>
    <gml:Edge gml:id="1270">
      <gml:directedNode orientation="-" xlink:href="#187"/>
      <gml:directedNode orientation="+" xlink:href="#188"/>
    </gml:Edge>
    <gml:Edge gml:id="1271">
      <gml:directedNode orientation="-" xlink:href="#188"/>
      <gml:directedNode orientation="+" xlink:href="#189"/>
    </gml:Edge>
    <gml:Edge gml:id="1272">
      <gml:directedNode orientation="-" xlink:href="#189"/>
      <gml:directedNode orientation="+" xlink:href="#184"/>
    </gml:Edge>
    <gml:Edge gml:id="1273">
      <gml:directedNode orientation="-" xlink:href="#187"/>
      <gml:directedNode orientation="+" xlink:href="#190"/>
    </gml:Edge>
    <gml:Edge gml:id="1274">
      <gml:directedNode orientation="-" xlink:href="#190"/>
      <gml:directedNode orientation="+" xlink:href="#191"/>
    </gml:Edge>
    <gml:Edge gml:id="1275">
      <gml:directedNode orientation="-" xlink:href="#191"/>
      <gml:directedNode orientation="+" xlink:href="#188"/>
    </gml:Edge>
    <gml:Edge gml:id="1276">
      <gml:directedNode orientation="-" xlink:href="#192"/>
      <gml:directedNode orientation="+" xlink:href="#193"/>
    </gml:Edge>
    <gml:Edge gml:id="1277">
      <gml:directedNode orientation="-" xlink:href="#193"/>
      <gml:directedNode orientation="+" xlink:href="#194"/>
    </gml:Edge>
    <gml:Edge gml:id="1278">
      <gml:directedNode orientation="-" xlink:href="#194"/>
      <gml:directedNode orientation="+" xlink:href="#195"/>
    </gml:Edge>
    <gml:Edge gml:id="1279">
      <gml:directedNode orientation="-" xlink:href="#195"/>
      <gml:directedNode orientation="+" xlink:href="#196"/>
    </gml:Edge>
    <gml:Edge gml:id="1280">
      <gml:directedNode orientation="-" xlink:href="#196"/>
      <gml:directedNode orientation="+" xlink:href="#197"/>
    </gml:Edge>
    <gml:Edge gml:id="1281">
      <gml:directedNode orientation="-" xlink:href="#197"/>
      <gml:directedNode orientation="+" xlink:href="#192"/>
    </gml:Edge>
    <gml:Edge gml:id="1282">
      <gml:directedNode orientation="-" xlink:href="#198"/>
      <gml:directedNode orientation="+" xlink:href="#199"/>
    </gml:Edge>
    <gml:Edge gml:id="1283">
      <gml:directedNode orientation="-" xlink:href="#199"/>
      <gml:directedNode orientation="+" xlink:href="#194"/>
    </gml:Edge>
    <gml:Edge gml:id="1284">
      <gml:directedNode orientation="-" xlink:href="#193"/>
      <gml:directedNode orientation="+" xlink:href="#198"/>
    </gml:Edge>
    <gml:Edge gml:id="1285">
      <gml:directedNode orientation="-" xlink:href="#200"/>
      <gml:directedNode orientation="+" xlink:href="#201"/>
    </gml:Edge>
    <gml:Edge gml:id="1286">
      <gml:directedNode orientation="-" xlink:href="#201"/>
      <gml:directedNode orientation="+" xlink:href="#202"/>
    </gml:Edge>
    <gml:Edge gml:id="1287">
      <gml:directedNode orientation="-" xlink:href="#202"/>
      <gml:directedNode orientation="+" xlink:href="#203"/>
    </gml:Edge>
    <gml:Edge gml:id="1288">
      <gml:directedNode orientation="-" xlink:href="#203"/>
      <gml:directedNode orientation="+" xlink:href="#204"/>
    </gml:Edge>
    <gml:Edge gml:id="1289">
      <gml:directedNode orientation="-" xlink:href="#204"/>
      <gml:directedNode orientation="+" xlink:href="#205"/>
    </gml:Edge>
    <gml:Edge gml:id="1290">
      <gml:directedNode orientation="-" xlink:href="#205"/>
      <gml:directedNode orientation="+" xlink:href="#200"/>
    </gml:Edge>
    <gml:Edge gml:id="1291">
      <gml:directedNode orientation="-" xlink:href="#206"/>
      <gml:directedNode orientation="+" xlink:href="#207"/>
    </gml:Edge>
    <gml:Edge gml:id="1292">
      <gml:directedNode orientation="-" xlink:href="#207"/>
      <gml:directedNode orientation="+" xlink:href="#202"/>
    </gml:Edge>
    <gml:Edge gml:id="1293">
      <gml:directedNode orientation="-" xlink:href="#201"/>
      <gml:directedNode orientation="+" xlink:href="#206"/>
    </gml:Edge>
    <gml:Edge gml:id="1294">
      <gml:directedNode orientation="-" xlink:href="#208"/>
      <gml:directedNode orientation="+" xlink:href="#209"/>
    </gml:Edge>
    <gml:Edge gml:id="1295">
      <gml:directedNode orientation="-" xlink:href="#209"/>
      <gml:directedNode orientation="+" xlink:href="#210"/>
    </gml:Edge>
    <gml:Edge gml:id="1296">
      <gml:directedNode orientation="-" xlink:href="#210"/>
      <gml:directedNode orientation="+" xlink:href="#211"/>
    </gml:Edge>
    <gml:Edge gml:id="1297">
      <gml:directedNode orientation="-" xlink:href="#211"/>
      <gml:directedNode orientation="+" xlink:href="#212"/>
    </gml:Edge>
    <gml:Edge gml:id="1298">
      <gml:directedNode orientation="-" xlink:href="#212"/>
      <gml:directedNode orientation="+" xlink:href="#213"/>
    </gml:Edge>
    <gml:Edge gml:id="1299">
      <gml:directedNode orientation="-" xlink:href="#213"/>
      <gml:directedNode orientation="+" xlink:href="#208"/>
    </gml:Edge>
    <gml:Edge gml:id="1300">
      <gml:directedNode orientation="-" xlink:href="#211"/>
      <gml:directedNode orientation="+" xlink:href="#214"/>
    </gml:Edge>
    <gml:Edge gml:id="1301">
      <gml:directedNode orientation="-" xlink:href="#214"/>
      <gml:directedNode orientation="+" xlink:href="#215"/>
    </gml:Edge>
    <gml:Edge gml:id="1302">
      <gml:directedNode orientation="-" xlink:href="#215"/>
      <gml:directedNode orientation="+" xlink:href="#212"/>
    </gml:Edge>
    <gml:Edge gml:id="1303">
      <gml:directedNode orientation="-" xlink:href="#216"/>
      <gml:directedNode orientation="+" xlink:href="#217"/>
    </gml:Edge>
    <gml:Edge gml:id="1304">
      <gml:directedNode orientation="-" xlink:href="#217"/>
      <gml:directedNode orientation="+" xlink:href="#218"/>
    </gml:Edge>
    <gml:Edge gml:id="1305">
      <gml:directedNode orientation="-" xlink:href="#218"/>
      <gml:directedNode orientation="+" xlink:href="#219"/>
    </gml:Edge>
    <gml:Edge gml:id="1306">
      <gml:directedNode orientation="-" xlink:href="#219"/>
      <gml:directedNode orientation="+" xlink:href="#220"/>
    </gml:Edge>
    <gml:Edge gml:id="1307">
      <gml:directedNode orientation="-" xlink:href="#220"/>
      <gml:directedNode orientation="+" xlink:href="#221"/>
    </gml:Edge>
    <gml:Edge gml:id="1308">
      <gml:directedNode orientation="-" xlink:href="#221"/>
      <gml:directedNode orientation="+" xlink:href="#216"/>
    </gml:Edge>
    <gml:Edge gml:id="1309">
      <gml:directedNode orientation="-" xlink:href="#222"/>
      <gml:directedNode orientation="+" xlink:href="#223"/>
    </gml:Edge>
    <gml:Edge gml:id="1310">
      <gml:directedNode orientation="-" xlink:href="#223"/>
      <gml:directedNode orientation="+" xlink:href="#218"/>
    </gml:Edge>
    <gml:Edge gml:id="1311">
      <gml:directedNode orientation="-" xlink:href="#217"/>
      <gml:directedNode orientation="+" xlink:href="#222"/>
    </gml:Edge>
    <gml:Edge gml:id="1312">
      <gml:directedNode orientation="-" xlink:href="#224"/>
      <gml:directedNode orientation="+" xlink:href="#225"/>
    </gml:Edge>
    <gml:Edge gml:id="1313">
      <gml:directedNode orientation="-" xlink:href="#225"/>
      <gml:directedNode orientation="+" xlink:href="#226"/>
    </gml:Edge>
    <gml:Edge gml:id="1314">
      <gml:directedNode orientation="-" xlink:href="#226"/>
      <gml:directedNode orientation="+" xlink:href="#227"/>
    </gml:Edge>
    <gml:Edge gml:id="1315">
      <gml:directedNode orientation="-" xlink:href="#227"/>
      <gml:directedNode orientation="+" xlink:href="#228"/>
    </gml:Edge>
    <gml:Edge gml:id="1316">
      <gml:directedNode orientation="-" xlink:href="#228"/>
      <gml:directedNode orientation="+" xlink:href="#229"/>
    </gml:Edge>
    <gml:Edge gml:id="1317">
      <gml:directedNode orientation="-" xlink:href="#229"/>
      <gml:directedNode orientation="+" xlink:href="#224"/>
    </gml:Edge>
    <gml:Edge gml:id="1318">
      <gml:directedNode orientation="-" xlink:href="#230"/>
      <gml:directedNode orientation="+" xlink:href="#231"/>
    </gml:Edge>
    <gml:Edge gml:id="1319">
      <gml:directedNode orientation="-" xlink:href="#231"/>
      <gml:directedNode orientation="+" xlink:href="#226"/>
    </gml:Edge>
    <gml:Edge gml:id="1320">
      <gml:directedNode orientation="-" xlink:href="#225"/>
      <gml:directedNode orientation="+" xlink:href="#230"/>
    </gml:Edge>
    <gml:Edge gml:id="1321">
      <gml:directedNode orientation="-" xlink:href="#232"/>
      <gml:directedNode orientation="+" xlink:href="#233"/>
    </gml:Edge>
    <gml:Edge gml:id="1322">
      <gml:directedNode orientation="-" xlink:href="#233"/>
      <gml:directedNode orientation="+" xlink:href="#234"/>
    </gml:Edge>
    <gml:Edge gml:id="1323">
      <gml:directedNode orientation="-" xlink:href="#234"/>
      <gml:directedNode orientation="+" xlink:href="#235"/>
    </gml:Edge>
    <gml:Edge gml:id="1324">
      <gml:directedNode orientation="-" xlink:href="#235"/>
      <gml:directedNode orientation="+" xlink:href="#236"/>
    </gml:Edge>
    <gml:Edge gml:id="1325">
      <gml:directedNode orientation="-" xlink:href="#236"/>
      <gml:directedNode orientation="+" xlink:href="#237"/>
    </gml:Edge>
    <gml:Edge gml:id="1326">
      <gml:directedNode orientation="-" xlink:href="#237"/>
      <gml:directedNode orientation="+" xlink:href="#232"/>
    </gml:Edge>
    <gml:Edge gml:id="1327">
      <gml:directedNode orientation="-" xlink:href="#235"/>
      <gml:directedNode orientation="+" xlink:href="#238"/>
    </gml:Edge>
    <gml:Edge gml:id="1328">
      <gml:directedNode orientation="-" xlink:href="#238"/>
      <gml:directedNode orientation="+" xlink:href="#239"/>
    </gml:Edge>
    <gml:Edge gml:id="1329">
      <gml:directedNode orientation="-" xlink:href="#239"/>
      <gml:directedNode orientation="+" xlink:href="#236"/>
    </gml:Edge>
    <gml:Edge gml:id="1330">
      <gml:directedNode orientation="-" xlink:href="#240"/>
      <gml:directedNode orientation="+" xlink:href="#241"/>
    </gml:Edge>
    <gml:Edge gml:id="1331">
      <gml:directedNode orientation="-" xlink:href="#241"/>
      <gml:directedNode orientation="+" xlink:href="#242"/>
    </gml:Edge>
    <gml:Edge gml:id="1332">
      <gml:directedNode orientation="-" xlink:href="#242"/>
      <gml:directedNode orientation="+" xlink:href="#243"/>
    </gml:Edge>
    <gml:Edge gml:id="1333">
      <gml:directedNode orientation="-" xlink:href="#243"/>
      <gml:directedNode orientation="+" xlink:href="#244"/>
    </gml:Edge>
    <gml:Edge gml:id="1334">
      <gml:directedNode orientation="-" xlink:href="#244"/>
      <gml:directedNode orientation="+" xlink:href="#245"/>
    </gml:Edge>
    <gml:Edge gml:id="1335">
      <gml:directedNode orientation="-" xlink:href="#245"/>
      <gml:directedNode orientation="+" xlink:href="#240"/>
    </gml:Edge>
    <gml:Edge gml:id="1336">
      <gml:directedNode orientation="-" xlink:href="#246"/>
      <gml:directedNode orientation="+" xlink:href="#247"/>
    </gml:Edge>
    <gml:Edge gml:id="1337">
      <gml:directedNode orientation="-" xlink:href="#247"/>
      <gml:directedNode orientation="+" xlink:href="#242"/>
    </gml:Edge>
    <gml:Edge gml:id="1338">
      <gml:directedNode orientation="-" xlink:href="#241"/>
      <gml:directedNode orientation="+" xlink:href="#246"/>
    </gml:Edge>
    <gml:Edge gml:id="1339">
      <gml:directedNode orientation="-" xlink:href="#248"/>
      <gml:directedNode orientation="+" xlink:href="#249"/>
    </gml:Edge>
    <gml:Edge gml:id="1340">
      <gml:directedNode orientation="-" xlink:href="#249"/>
      <gml:directedNode orientation="+" xlink:href="#250"/>
    </gml:Edge>
    <gml:Edge gml:id="1341">
      <gml:directedNode orientation="-" xlink:href="#250"/>
      <gml:directedNode orientation="+" xlink:href="#251"/>
    </gml:Edge>
    <gml:Edge gml:id="1342">
      <gml:directedNode orientation="-" xlink:href="#251"/>
      <gml:directedNode orientation="+" xlink:href="#252"/>
    </gml:Edge>
    <gml:Edge gml:id="1343">
      <gml:directedNode orientation="-" xlink:href="#252"/>
      <gml:directedNode orientation="+" xlink:href="#253"/>
    </gml:Edge>
    <gml:Edge gml:id="1344">
      <gml:directedNode orientation="-" xlink:href="#253"/>
      <gml:directedNode orientation="+" xlink:href="#248"/>
    </gml:Edge>
    <gml:Edge gml:id="1345">
      <gml:directedNode orientation="-" xlink:href="#254"/>
      <gml:directedNode orientation="+" xlink:href="#255"/>
    </gml:Edge>
    <gml:Edge gml:id="1346">
      <gml:directedNode orientation="-" xlink:href="#255"/>
      <gml:directedNode orientation="+" xlink:href="#250"/>
    </gml:Edge>
    <gml:Edge gml:id="1347">
      <gml:directedNode orientation="-" xlink:href="#249"/>
      <gml:directedNode orientation="+" xlink:href="#254"/>
    </gml:Edge>
    <gml:Edge gml:id="1348">
      <gml:directedNode orientation="-" xlink:href="#256"/>
      <gml:directedNode orientation="+" xlink:href="#257"/>
    </gml:Edge>
    <gml:Edge gml:id="1349">
      <gml:directedNode orientation="-" xlink:href="#257"/>
      <gml:directedNode orientation="+" xlink:href="#258"/>
    </gml:Edge>
    <gml:Edge gml:id="1350">
      <gml:directedNode orientation="-" xlink:href="#258"/>
      <gml:directedNode orientation="+" xlink:href="#259"/>
    </gml:Edge>
    <gml:Edge gml:id="1351">
      <gml:directedNode orientation="-" xlink:href="#259"/>
      <gml:directedNode orientation="+" xlink:href="#260"/>
    </gml:Edge>
    <gml:Edge gml:id="1352">
      <gml:directedNode orientation="-" xlink:href="#260"/>
      <gml:directedNode orientation="+" xlink:href="#261"/>
    </gml:Edge>
    <gml:Edge gml:id="1353">
      <gml:directedNode orientation="-" xlink:href="#261"/>
      <gml:directedNode orientation="+" xlink:href="#256"/>
    </gml:Edge>
    <gml:Edge gml:id="1354">
      <gml:directedNode orientation="-" xlink:href="#259"/>
      <gml:directedNode orientation="+" xlink:href="#262"/>
    </gml:Edge>
    <gml:Edge gml:id="1355">
      <gml:directedNode orientation="-" xlink:href="#262"/>
      <gml:directedNode orientation="+" xlink:href="#263"/>
    </gml:Edge>
    <gml:Edge gml:id="1356">
      <gml:directedNode orientation="-" xlink:href="#263"/>
      <gml:directedNode orientation="+" xlink:href="#260"/>
    </gml:Edge>
    <gml:Edge gml:id="1357">
      <gml:directedNode orientation="-" xlink:href="#264"/>
      <gml:directedNode orientation="+" xlink:href="#265"/>
    </gml:Edge>
    <gml:Edge gml:id="1358">
      <gml:directedNode orientation="-" xlink:href="#265"/>
      <gml:directedNode orientation="+" xlink:href="#266"/>
    </gml:Edge>
    <gml:Edge gml:id="1359">
      <gml:directedNode orientation="-" xlink:href="#266"/>
      <gml:directedNode orientation="+" xlink:href="#267"/>
    </gml:Edge>
    <gml:Edge gml:id="1360">
      <gml:directedNode orientation="-" xlink:href="#267"/>
      <gml:directedNode orientation="+" xlink:href="#268"/>
    </gml:Edge>
    <gml:Edge gml:id="1361">
      <gml:directedNode orientation="-" xlink:href="#268"/>
      <gml:directedNode orientation="+" xlink:href="#269"/>
    </gml:Edge>
    <gml:Edge gml:id="1362">
      <gml:directedNode orientation="-" xlink:href="#269"/>
      <gml:directedNode orientation="+" xlink:href="#264"/>
    </gml:Edge>
    <gml:Edge gml:id="1363">
      <gml:directedNode orientation="-" xlink:href="#270"/>
      <gml:directedNode orientation="+" xlink:href="#271"/>
    </gml:Edge>
    <gml:Edge gml:id="1364">
      <gml:directedNode orientation="-" xlink:href="#271"/>
      <gml:directedNode orientation="+" xlink:href="#266"/>
    </gml:Edge>
    <gml:Edge gml:id="1365">
      <gml:directedNode orientation="-" xlink:href="#265"/>
      <gml:directedNode orientation="+" xlink:href="#270"/>
    </gml:Edge>
    <gml:Edge gml:id="1366">
      <gml:directedNode orientation="-" xlink:href="#272"/>
      <gml:directedNode orientation="+" xlink:href="#273"/>
    </gml:Edge>
    <gml:Edge gml:id="1367">
      <gml:directedNode orientation="-" xlink:href="#273"/>
      <gml:directedNode orientation="+" xlink:href="#274"/>
    </gml:Edge>
    <gml:Edge gml:id="1368">
      <gml:directedNode orientation="-" xlink:href="#274"/>
      <gml:directedNode orientation="+" xlink:href="#275"/>
    </gml:Edge>
    <gml:Edge gml:id="1369">
      <gml:directedNode orientation="-" xlink:href="#275"/>
      <gml:directedNode orientation="+" xlink:href="#276"/>
    </gml:Edge>
    <gml:Edge gml:id="1370">
      <gml:directedNode orientation="-" xlink:href="#276"/>
      <gml:directedNode orientation="+" xlink:href="#277"/>
    </gml:Edge>
    <gml:Edge gml:id="1371">
      <gml:directedNode orientation="-" xlink:href="#277"/>
      <gml:directedNode orientation="+" xlink:href="#272"/>
    </gml:Edge>
    <gml:Edge gml:id="1372">
      <gml:directedNode orientation="-" xlink:href="#278"/>
      <gml:directedNode orientation="+" xlink:href="#279"/>
    </gml:Edge>
    <gml:Edge gml:id="1373">
      <gml:directedNode orientation="-" xlink:href="#279"/>
      <gml:directedNode orientation="+" xlink:href="#274"/>
    </gml:Edge>
    <gml:Edge gml:id="1374">
      <gml:directedNode orientation="-" xlink:href="#273"/>
      <gml:directedNode orientation="+" xlink:href="#278"/>
    </gml:Edge>
    <gml:Edge gml:id="1375">
      <gml:directedNode orientation="-" xlink:href="#280"/>
      <gml:directedNode orientation="+" xlink:href="#281"/>
    </gml:Edge>
    <gml:Edge gml:id="1376">
      <gml:directedNode orientation="-" xlink:href="#281"/>
      <gml:directedNode orientation="+" xlink:href="#282"/>
    </gml:Edge>
    <gml:Edge gml:id="1377">
      <gml:directedNode orientation="-" xlink:href="#282"/>
      <gml:directedNode orientation="+" xlink:href="#283"/>
    </gml:Edge>
    <gml:Edge gml:id="1378">
      <gml:directedNode orientation="-" xlink:href="#283"/>
      <gml:directedNode orientation="+" xlink:href="#284"/>
    </gml:Edge>
    <gml:Edge gml:id="1379">
      <gml:directedNode orientation="-" xlink:href="#284"/>
      <gml:directedNode orientation="+" xlink:href="#285"/>
    </gml:Edge>
    <gml:Edge gml:id="1380">
      <gml:directedNode orientation="-" xlink:href="#285"/>
      <gml:directedNode orientation="+" xlink:href="#280"/>
    </gml:Edge>
    <gml:Edge gml:id="1381">
      <gml:directedNode orientation="-" xlink:href="#283"/>
      <gml:directedNode orientation="+" xlink:href="#286"/>
    </gml:Edge>
    <gml:Edge gml:id="1382">
      <gml:directedNode orientation="-" xlink:href="#286"/>
      <gml:directedNode orientation="+" xlink:href="#287"/>
    </gml:Edge>
    <gml:Edge gml:id="1383">
      <gml:directedNode orientation="-" xlink:href="#287"/>
      <gml:directedNode orientation="+" xlink:href="#284"/>
    </gml:Edge>
    <gml:Edge gml:id="1384">
      <gml:directedNode orientation="-" xlink:href="#288"/>
      <gml:directedNode orientation="+" xlink:href="#289"/>
    </gml:Edge>
    <gml:Edge gml:id="1385">
      <gml:directedNode orientation="-" xlink:href="#289"/>
      <gml:directedNode orientation="+" xlink:href="#290"/>
    </gml:Edge>
    <gml:Edge gml:id="1386">
      <gml:directedNode orientation="-" xlink:href="#290"/>
      <gml:directedNode orientation="+" xlink:href="#291"/>
    </gml:Edge>
    <gml:Edge gml:id="1387">
      <gml:directedNode orientation="-" xlink:href="#291"/>
      <gml:directedNode orientation="+" xlink:href="#292"/>
    </gml:Edge>
    <gml:Edge gml:id="1388">
      <gml:directedNode orientation="-" xlink:href="#292"/>
      <gml:directedNode orientation="+" xlink:href="#293"/>
    </gml:Edge>
    <gml:Edge gml:id="1389">
      <gml:directedNode orientation="-" xlink:href="#293"/>
      <gml:directedNode orientation="+" xlink:href="#288"/>
    </gml:Edge>
    <gml:Edge gml:id="1390">
      <gml:directedNode orientation="-" xlink:href="#294"/>
      <gml:directedNode orientation="+" xlink:href="#295"/>
    </gml:Edge>
    <gml:Edge gml:id="1391">
      <gml:directedNode orientation="-" xlink:href="#295"/>
      <gml:directedNode orientation="+" xlink:href="#290"/>
    </gml:Edge>
    <gml:Edge gml:id="1392">
      <gml:directedNode orientation="-" xlink:href="#289"/>
      <gml:directedNode orientation="+" xlink:href="#294"/>
    </gml:Edge>
    <gml:Edge gml:id="1393">
      <gml:directedNode orientation="-" xlink:href="#296"/>
      <gml:directedNode orientation="+" xlink:href="#297"/>
    </gml:Edge>
    <gml:Edge gml:id="1394">
      <gml:directedNode orientation="-" xlink:href="#297"/>
      <gml:directedNode orientation="+" xlink:href="#298"/>
    </gml:Edge>
    <gml:Edge gml:id="1395">
      <gml:directedNode orientation="-" xlink:href="#298"/>
      <gml:directedNode orientation="+" xlink:href="#299"/>
    </gml:Edge>
    <gml:Edge gml:id="1396">
      <gml:directedNode orientation="-" xlink:href="#299"/>
      <gml:directedNode orientation="+" xlink:href="#300"/>
    </gml:Edge>
    <gml:Edge gml:id="1397">
      <gml:directedNode orientation="-" xlink:href="#300"/>
      <gml:directedNode orientation="+" xlink:href="#301"/>
    </gml:Edge>
    <gml:Edge gml:id="1398">
      <gml:directedNode orientation="-" xlink:href="#301"/>
      <gml:directedNode orientation="+" xlink:href="#296"/>
    </gml:Edge>
    <gml:Edge gml:id="1399">
      <gml:directedNode orientation="-" xlink:href="#302"/>
      <gml:directedNode orientation="+" xlink:href="#303"/>
    </gml:Edge>
    <gml:Edge gml:id="1400">
      <gml:directedNode orientation="-" xlink:href="#303"/>
      <gml:directedNode orientation="+" xlink:href="#298"/>
    </gml:Edge>
    <gml:Edge gml:id="1401">
      <gml:directedNode orientation="-" xlink:href="#297"/>
      <gml:directedNode orientation="+" xlink:href="#302"/>
    </gml:Edge>
    <gml:Edge gml:id="1402">
      <gml:directedNode orientation="-" xlink:href="#304"/>
      <gml:directedNode orientation="+" xlink:href="#305"/>
    </gml:Edge>
    <gml:Edge gml:id="1403">
      <gml:directedNode orientation="-" xlink:href="#305"/>
      <gml:directedNode orientation="+" xlink:href="#306"/>
    </gml:Edge>
    <gml:Edge gml:id="1404">
      <gml:directedNode orientation="-" xlink:href="#306"/>
      <gml:directedNode orientation="+" xlink:href="#307"/>
    </gml:Edge>
    <gml:Edge gml:id="1405">
      <gml:directedNode orientation="-" xlink:href="#307"/>
      <gml:directedNode orientation="+" xlink:href="#308"/>
    </gml:Edge>
    <gml:Edge gml:id="1406">
      <gml:directedNode orientation="-" xlink:href="#308"/>
      <gml:directedNode orientation="+" xlink:href="#309"/>
    </gml:Edge>
    <gml:Edge gml:id="1407">
      <gml:directedNode orientation="-" xlink:href="#309"/>
      <gml:directedNode orientation="+" xlink:href="#304"/>
    </gml:Edge>
    <gml:Edge gml:id="1408">
      <gml:directedNode orientation="-" xlink:href="#307"/>
      <gml:directedNode orientation="+" xlink:href="#310"/>
    </gml:Edge>
    <gml:Edge gml:id="1409">
      <gml:directedNode orientation="-" xlink:href="#310"/>
      <gml:directedNode orientation="+" xlink:href="#311"/>
    </gml:Edge>
    <gml:Edge gml:id="1410">
      <gml:directedNode orientation="-" xlink:href="#311"/>
      <gml:directedNode orientation="+" xlink:href="#308"/>
    </gml:Edge>
    <gml:Edge gml:id="1411">
      <gml:directedNode orientation="-" xlink:href="#312"/>
      <gml:directedNode orientation="+" xlink:href="#313"/>
    </gml:Edge>
    <gml:Edge gml:id="1412">
      <gml:directedNode orientation="-" xlink:href="#313"/>
      <gml:directedNode orientation="+" xlink:href="#314"/>
    </gml:Edge>
    <gml:Edge gml:id="1413">
      <gml:directedNode orientation="-" xlink:href="#314"/>
      <gml:directedNode orientation="+" xlink:href="#315"/>
    </gml:Edge>
    <gml:Edge gml:id="1414">
      <gml:directedNode orientation="-" xlink:href="#315"/>
      <gml:directedNode orientation="+" xlink:href="#316"/>
    </gml:Edge>
    <gml:Edge gml:id="1415">
      <gml:directedNode orientation="-" xlink:href="#316"/>
      <gml:directedNode orientation="+" xlink:href="#317"/>
    </gml:Edge>
    <gml:Edge gml:id="1416">
      <gml:directedNode orientation="-" xlink:href="#317"/>
      <gml:directedNode orientation="+" xlink:href="#312"/>
    </gml:Edge>
    <gml:Edge gml:id="1417">
      <gml:directedNode orientation="-" xlink:href="#318"/>
      <gml:directedNode orientation="+" xlink:href="#319"/>
    </gml:Edge>
    <gml:Edge gml:id="1418">
      <gml:directedNode orientation="-" xlink:href="#319"/>
      <gml:directedNode orientation="+" xlink:href="#314"/>
    </gml:Edge>
    <gml:Edge gml:id="1419">
      <gml:directedNode orientation="-" xlink:href="#313"/>
      <gml:directedNode orientation="+" xlink:href="#318"/>
    </gml:Edge>
    <gml:Edge gml:id="1420">
      <gml:directedNode orientation="-" xlink:href="#320"/>
      <gml:directedNode orientation="+" xlink:href="#321"/>
    </gml:Edge>
    <gml:Edge gml:id="1421">
      <gml:directedNode orientation="-" xlink:href="#321"/>
      <gml:directedNode orientation="+" xlink:href="#322"/>
    </gml:Edge>
    <gml:Edge gml:id="1422">
      <gml:directedNode orientation="-" xlink:href="#322"/>
      <gml:directedNode orientation="+" xlink:href="#323"/>
    </gml:Edge>
    <gml:Edge gml:id="1423">
      <gml:directedNode orientation="-" xlink:href="#323"/>
      <gml:directedNode orientation="+" xlink:href="#324"/>
    </gml:Edge>
    <gml:Edge gml:id="1424">
      <gml:directedNode orientation="-" xlink:href="#324"/>
      <gml:directedNode orientation="+" xlink:href="#325"/>
    </gml:Edge>
    <gml:Edge gml:id="1425">
      <gml:directedNode orientation="-" xlink:href="#325"/>
      <gml:directedNode orientation="+" xlink:href="#320"/>
    </gml:Edge>
    <gml:Edge gml:id="1426">
      <gml:directedNode orientation="-" xlink:href="#326"/>
      <gml:directedNode orientation="+" xlink:href="#327"/>
    </gml:Edge>
    <gml:Edge gml:id="1427">
      <gml:directedNode orientation="-" xlink:href="#327"/>
      <gml:directedNode orientation="+" xlink:href="#322"/>
    </gml:Edge>
    <gml:Edge gml:id="1428">
      <gml:directedNode orientation="-" xlink:href="#321"/>
      <gml:directedNode orientation="+" xlink:href="#326"/>
    </gml:Edge>
    <gml:Edge gml:id="1429">
      <gml:directedNode orientation="-" xlink:href="#328"/>
      <gml:directedNode orientation="+" xlink:href="#329"/>
    </gml:Edge>
    <gml:Edge gml:id="1430">
      <gml:directedNode orientation="-" xlink:href="#329"/>
      <gml:directedNode orientation="+" xlink:href="#330"/>
    </gml:Edge>
    <gml:Edge gml:id="1431">
      <gml:directedNode orientation="-" xlink:href="#330"/>
      <gml:directedNode orientation="+" xlink:href="#331"/>
    </gml:Edge>
    <gml:Edge gml:id="1432">
      <gml:directedNode orientation="-" xlink:href="#331"/>
      <gml:directedNode orientation="+" xlink:href="#332"/>
    </gml:Edge>
    <gml:Edge gml:id="1433">
      <gml:directedNode orientation="-" xlink:href="#332"/>
      <gml:directedNode orientation="+" xlink:href="#333"/>
    </gml:Edge>
    <gml:Edge gml:id="1434">
      <gml:directedNode orientation="-" xlink:href="#333"/>
      <gml:directedNode orientation="+" xlink:href="#328"/>
    </gml:Edge>
    <gml:Edge gml:id="1435">
      <gml:directedNode orientation="-" xlink:href="#331"/>
      <gml:directedNode orientation="+" xlink:href="#334"/>
    </gml:Edge>
    <gml:Edge gml:id="1436">
      <gml:directedNode orientation="-" xlink:href="#334"/>
      <gml:directedNode orientation="+" xlink:href="#335"/>
    </gml:Edge>
    <gml:Edge gml:id="1437">
      <gml:directedNode orientation="-" xlink:href="#335"/>
      <gml:directedNode orientation="+" xlink:href="#332"/>
    </gml:Edge>
    <gml:Edge gml:id="1438">
      <gml:directedNode orientation="-" xlink:href="#336"/>
      <gml:directedNode orientation="+" xlink:href="#337"/>
    </gml:Edge>
    <gml:Edge gml:id="1439">
      <gml:directedNode orientation="-" xlink:href="#337"/>
      <gml:directedNode orientation="+" xlink:href="#338"/>
    </gml:Edge>
    <gml:Edge gml:id="1440">
      <gml:directedNode orientation="-" xlink:href="#338"/>
      <gml:directedNode orientation="+" xlink:href="#339"/>
    </gml:Edge>
    <gml:Edge gml:id="1441">
      <gml:directedNode orientation="-" xlink:href="#339"/>
      <gml:directedNode orientation="+" xlink:href="#340"/>
    </gml:Edge>
    <gml:Edge gml:id="1442">
      <gml:directedNode orientation="-" xlink:href="#340"/>
      <gml:directedNode orientation="+" xlink:href="#341"/>
    </gml:Edge>
    <gml:Edge gml:id="1443">
      <gml:directedNode orientation="-" xlink:href="#341"/>
      <gml:directedNode orientation="+" xlink:href="#336"/>
    </gml:Edge>
    <gml:Edge gml:id="1444">
      <gml:directedNode orientation="-" xlink:href="#342"/>
      <gml:directedNode orientation="+" xlink:href="#343"/>
    </gml:Edge>
    <gml:Edge gml:id="1445">
      <gml:directedNode orientation="-" xlink:href="#343"/>
      <gml:directedNode orientation="+" xlink:href="#338"/>
    </gml:Edge>
    <gml:Edge gml:id="1446">
      <gml:directedNode orientation="-" xlink:href="#337"/>
      <gml:directedNode orientation="+" xlink:href="#342"/>
    </gml:Edge>
    <gml:Edge gml:id="1447">
      <gml:directedNode orientation="-" xlink:href="#344"/>
      <gml:directedNode orientation="+" xlink:href="#345"/>
    </gml:Edge>
    <gml:Edge gml:id="1448">
      <gml:directedNode orientation="-" xlink:href="#345"/>
      <gml:directedNode orientation="+" xlink:href="#346"/>
    </gml:Edge>
    <gml:Edge gml:id="1449">
      <gml:directedNode orientation="-" xlink:href="#346"/>
      <gml:directedNode orientation="+" xlink:href="#347"/>
    </gml:Edge>
    <gml:Edge gml:id="1450">
      <gml:directedNode orientation="-" xlink:href="#347"/>
      <gml:directedNode orientation="+" xlink:href="#348"/>
    </gml:Edge>
    <gml:Edge gml:id="1451">
      <gml:directedNode orientation="-" xlink:href="#348"/>
      <gml:directedNode orientation="+" xlink:href="#349"/>
    </gml:Edge>
    <gml:Edge gml:id="1452">
      <gml:directedNode orientation="-" xlink:href="#349"/>
      <gml:directedNode orientation="+" xlink:href="#344"/>
    </gml:Edge>
    <gml:Edge gml:id="1453">
      <gml:directedNode orientation="-" xlink:href="#350"/>
      <gml:directedNode orientation="+" xlink:href="#351"/>
    </gml:Edge>
    <gml:Edge gml:id="1454">
      <gml:directedNode orientation="-" xlink:href="#351"/>
      <gml:directedNode orientation="+" xlink:href="#346"/>
    </gml:Edge>
    <gml:Edge gml:id="1455">
      <gml:directedNode orientation="-" xlink:href="#345"/>
      <gml:directedNode orientation="+" xlink:href="#350"/>
    </gml:Edge>
    <gml:Edge gml:id="1456">
      <gml:directedNode orientation="-" xlink:href="#352"/>
      <gml:directedNode orientation="+" xlink:href="#353"/>
    </gml:Edge>
    <gml:Edge gml:id="1457">
      <gml:directedNode orientation="-" xlink:href="#353"/>
      <gml:directedNode orientation="+" xlink:href="#354"/>
    </gml:Edge>
    <gml:Edge gml:id="1458">
      <gml:directedNode orientation="-" xlink:href="#354"/>
      <gml:directedNode orientation="+" xlink:href="#355"/>
    </gml:Edge>
    <gml:Edge gml:id="1459">
      <gml:directedNode orientation="-" xlink:href="#355"/>
      <gml:directedNode orientation="+" xlink:href="#356"/>
    </gml:Edge>
    <gml:Edge gml:id="1460">
      <gml:directedNode orientation="-" xlink:href="#356"/>
      <gml:directedNode orientation="+" xlink:href="#357"/>
    </gml:Edge>
    <gml:Edge gml:id="1461">
      <gml:directedNode orientation="-" xlink:href="#357"/>
      <gml:directedNode orientation="+" xlink:href="#352"/>
    </gml:Edge>
    <gml:Edge gml:id="1462">
      <gml:directedNode orientation="-" xlink:href="#355"/>
      <gml:directedNode orientation="+" xlink:href="#358"/>
    </gml:Edge>
    <gml:Edge gml:id="1463">
      <gml:directedNode orientation="-" xlink:href="#358"/>
      <gml:directedNode orientation="+" xlink:href="#359"/>
    </gml:Edge>
    <gml:Edge gml:id="1464">
      <gml:directedNode orientation="-" xlink:href="#359"/>
      <gml:directedNode orientation="+" xlink:href="#356"/>
    </gml:Edge>
    <gml:Edge gml:id="1465">
      <gml:directedNode orientation="-" xlink:href="#360"/>
      <gml:directedNode orientation="+" xlink:href="#361"/>
    </gml:Edge>
    <gml:Edge gml:id="1466">
      <gml:directedNode orientation="-" xlink:href="#361"/>
      <gml:directedNode orientation="+" xlink:href="#362"/>
    </gml:Edge>
    <gml:Edge gml:id="1467">
      <gml:directedNode orientation="-" xlink:href="#362"/>
      <gml:directedNode orientation="+" xlink:href="#363"/>
    </gml:Edge>
    <gml:Edge gml:id="1468">
      <gml:directedNode orientation="-" xlink:href="#363"/>
      <gml:directedNode orientation="+" xlink:href="#364"/>
    </gml:Edge>
    <gml:Edge gml:id="1469">
      <gml:directedNode orientation="-" xlink:href="#364"/>
      <gml:directedNode orientation="+" xlink:href="#365"/>
    </gml:Edge>
    <gml:Edge gml:id="1470">
      <gml:directedNode orientation="-" xlink:href="#365"/>
      <gml:directedNode orientation="+" xlink:href="#360"/>
    </gml:Edge>
    <gml:Edge gml:id="1471">
      <gml:directedNode orientation="-" xlink:href="#366"/>
      <gml:directedNode orientation="+" xlink:href="#367"/>
    </gml:Edge>
    <gml:Edge gml:id="1472">
      <gml:directedNode orientation="-" xlink:href="#367"/>
      <gml:directedNode orientation="+" xlink:href="#362"/>
    </gml:Edge>
    <gml:Edge gml:id="1473">
      <gml:directedNode orientation="-" xlink:href="#361"/>
      <gml:directedNode orientation="+" xlink:href="#366"/>
    </gml:Edge>
    <gml:Edge gml:id="1474">
      <gml:directedNode orientation="-" xlink:href="#368"/>
      <gml:directedNode orientation="+" xlink:href="#369"/>
    </gml:Edge>
    <gml:Edge gml:id="1475">
      <gml:directedNode orientation="-" xlink:href="#369"/>
      <gml:directedNode orientation="+" xlink:href="#370"/>
    </gml:Edge>
    <gml:Edge gml:id="1476">
      <gml:directedNode orientation="-" xlink:href="#370"/>
      <gml:directedNode orientation="+" xlink:href="#371"/>
    </gml:Edge>
    <gml:Edge gml:id="1477">
      <gml:directedNode orientation="-" xlink:href="#371"/>
      <gml:directedNode orientation="+" xlink:href="#372"/>
    </gml:Edge>
    <gml:Edge gml:id="1478">
      <gml:directedNode orientation="-" xlink:href="#372"/>
      <gml:directedNode orientation="+" xlink:href="#373"/>
    </gml:Edge>
    <gml:Edge gml:id="1479">
      <gml:directedNode orientation="-" xlink:href="#373"/>
      <gml:directedNode orientation="+" xlink:href="#368"/>
    </gml:Edge>
    <gml:Edge gml:id="1480">
      <gml:directedNode orientation="-" xlink:href="#374"/>
      <gml:directedNode orientation="+" xlink:href="#375"/>
    </gml:Edge>
    <gml:Edge gml:id="1481">
      <gml:directedNode orientation="-" xlink:href="#375"/>
      <gml:directedNode orientation="+" xlink:href="#370"/>
    </gml:Edge>
    <gml:Edge gml:id="1482">
      <gml:directedNode orientation="-" xlink:href="#369"/>
      <gml:directedNode orientation="+" xlink:href="#374"/>
    </gml:Edge>
    <gml:Edge gml:id="1483">
      <gml:directedNode orientation="-" xlink:href="#376"/>
      <gml:directedNode orientation="+" xlink:href="#377"/>
    </gml:Edge>
    <gml:Edge gml:id="1484">
      <gml:directedNode orientation="-" xlink:href="#377"/>
      <gml:directedNode orientation="+" xlink:href="#378"/>
    </gml:Edge>
    <gml:Edge gml:id="1485">
      <gml:directedNode orientation="-" xlink:href="#378"/>
      <gml:directedNode orientation="+" xlink:href="#379"/>
    </gml:Edge>
    <gml:Edge gml:id="1486">
      <gml:directedNode orientation="-" xlink:href="#379"/>
      <gml:directedNode orientation="+" xlink:href="#380"/>
    </gml:Edge>
    <gml:Edge gml:id="1487">
      <gml:directedNode orientation="-" xlink:href="#380"/>
      <gml:directedNode orientation="+" xlink:href="#381"/>
    </gml:Edge>
    <gml:Edge gml:id="1488">
      <gml:directedNode orientation="-" xlink:href="#381"/>
      <gml:directedNode orientation="+" xlink:href="#376"/>
    </gml:Edge>
    <gml:Edge gml:id="1489">
      <gml:directedNode orientation="-" xlink:href="#379"/>
      <gml:directedNode orientation="+" xlink:href="#382"/>
    </gml:Edge>
    <gml:Edge gml:id="1490">
      <gml:directedNode orientation="-" xlink:href="#382"/>
      <gml:directedNode orientation="+" xlink:href="#383"/>
    </gml:Edge>
    <gml:Edge gml:id="1491">
      <gml:directedNode orientation="-" xlink:href="#383"/>
      <gml:directedNode orientation="+" xlink:href="#380"/>
    </gml:Edge>
    <gml:Edge gml:id="1492">
      <gml:directedNode orientation="-" xlink:href="#384"/>
      <gml:directedNode orientation="+" xlink:href="#385"/>
    </gml:Edge>
    <gml:Edge gml:id="1493">
      <gml:directedNode orientation="-" xlink:href="#385"/>
      <gml:directedNode orientation="+" xlink:href="#386"/>
    </gml:Edge>
    <gml:Edge gml:id="1494">
      <gml:directedNode orientation="-" xlink:href="#386"/>
      <gml:directedNode orientation="+" xlink:href="#387"/>
    </gml:Edge>
    <gml:Edge gml:id="1495">
      <gml:directedNode orientation="-" xlink:href="#387"/>
      <gml:directedNode orientation="+" xlink:href="#388"/>
    </gml:Edge>
    <gml:Edge gml:id="1496">
      <gml:directedNode orientation="-" xlink:href="#388"/>
      <gml:directedNode orientation="+" xlink:href="#389"/>
    </gml:Edge>
    <gml:Edge gml:id="1497">
      <gml:directedNode orientation="-" xlink:href="#389"/>
      <gml:directedNode orientation="+" xlink:href="#384"/>
    </gml:Edge>
    <gml:Edge gml:id="1498">
      <gml:directedNode orientation="-" xlink:href="#390"/>
      <gml:directedNode orientation="+" xlink:href="#391"/>
    </gml:Edge>
    <gml:Edge gml:id="1499">
      <gml:directedNode orientation="-" xlink:href="#391"/>
      <gml:directedNode orientation="+" xlink:href="#386"/>
    </gml:Edge>
    <gml:Edge gml:id="1500">
      <gml:directedNode orientation="-" xlink:href="#385"/>
      <gml:directedNode orientation="+" xlink:href="#390"/>
    </gml:Edge>
    <gml:Edge gml:id="1501">
      <gml:directedNode orientation="-" xlink:href="#392"/>
      <gml:directedNode orientation="+" xlink:href="#393"/>
    </gml:Edge>
    <gml:Edge gml:id="1502">
      <gml:directedNode orientation="-" xlink:href="#393"/>
      <gml:directedNode orientation="+" xlink:href="#394"/>
    </gml:Edge>
    <gml:Edge gml:id="1503">
      <gml:directedNode orientation="-" xlink:href="#394"/>
      <gml:directedNode orientation="+" xlink:href="#395"/>
    </gml:Edge>
    <gml:Edge gml:id="1504">
      <gml:directedNode orientation="-" xlink:href="#395"/>
      <gml:directedNode orientation="+" xlink:href="#396"/>
    </gml:Edge>
    <gml:Edge gml:id="1505">
      <gml:directedNode orientation="-" xlink:href="#396"/>
      <gml:directedNode orientation="+" xlink:href="#397"/>
    </gml:Edge>
    <gml:Edge gml:id="1506">
      <gml:directedNode orientation="-" xlink:href="#397"/>
      <gml:directedNode orientation="+" xlink:href="#392"/>
    </gml:Edge>
    <gml:Edge gml:id="1507">
      <gml:directedNode orientation="-" xlink:href="#398"/>
      <gml:directedNode orientation="+" xlink:href="#399"/>
    </gml:Edge>
    <gml:Edge gml:id="1508">
      <gml:directedNode orientation="-" xlink:href="#399"/>
      <gml:directedNode orientation="+" xlink:href="#394"/>
    </gml:Edge>
    <gml:Edge gml:id="1509">
      <gml:directedNode orientation="-" xlink:href="#393"/>
      <gml:directedNode orientation="+" xlink:href="#398"/>
    </gml:Edge>
    <gml:Edge gml:id="1510">
      <gml:directedNode orientation="-" xlink:href="#400"/>
      <gml:directedNode orientation="+" xlink:href="#401"/>
    </gml:Edge>
    <gml:Edge gml:id="1511">
      <gml:directedNode orientation="-" xlink:href="#401"/>
      <gml:directedNode orientation="+" xlink:href="#402"/>
    </gml:Edge>
    <gml:Edge gml:id="1512">
      <gml:directedNode orientation="-" xlink:href="#402"/>
      <gml:directedNode orientation="+" xlink:href="#403"/>
    </gml:Edge>
    <gml:Edge gml:id="1513">
      <gml:directedNode orientation="-" xlink:href="#403"/>
      <gml:directedNode orientation="+" xlink:href="#404"/>
    </gml:Edge>
    <gml:Edge gml:id="1514">
      <gml:directedNode orientation="-" xlink:href="#404"/>
      <gml:directedNode orientation="+" xlink:href="#405"/>
    </gml:Edge>
    <gml:Edge gml:id="1515">
      <gml:directedNode orientation="-" xlink:href="#405"/>
      <gml:directedNode orientation="+" xlink:href="#400"/>
    </gml:Edge>
    <gml:Edge gml:id="1516">
      <gml:directedNode orientation="-" xlink:href="#403"/>
      <gml:directedNode orientation="+" xlink:href="#406"/>
    </gml:Edge>
    <gml:Edge gml:id="1517">
      <gml:directedNode orientation="-" xlink:href="#406"/>
      <gml:directedNode orientation="+" xlink:href="#407"/>
    </gml:Edge>
    <gml:Edge gml:id="1518">
      <gml:directedNode orientation="-" xlink:href="#407"/>
      <gml:directedNode orientation="+" xlink:href="#404"/>
    </gml:Edge>
    <gml:Edge gml:id="1519">
      <gml:directedNode orientation="-" xlink:href="#408"/>
      <gml:directedNode orientation="+" xlink:href="#409"/>
    </gml:Edge>
    <gml:Edge gml:id="1520">
      <gml:directedNode orientation="-" xlink:href="#409"/>
      <gml:directedNode orientation="+" xlink:href="#410"/>
    </gml:Edge>
    <gml:Edge gml:id="1521">
      <gml:directedNode orientation="-" xlink:href="#410"/>
      <gml:directedNode orientation="+" xlink:href="#411"/>
    </gml:Edge>
    <gml:Edge gml:id="1522">
      <gml:directedNode orientation="-" xlink:href="#411"/>
      <gml:directedNode orientation="+" xlink:href="#412"/>
    </gml:Edge>
    <gml:Edge gml:id="1523">
      <gml:directedNode orientation="-" xlink:href="#412"/>
      <gml:directedNode orientation="+" xlink:href="#413"/>
    </gml:Edge>
    <gml:Edge gml:id="1524">
      <gml:directedNode orientation="-" xlink:href="#413"/>
      <gml:directedNode orientation="+" xlink:href="#408"/>
    </gml:Edge>
    <gml:Edge gml:id="1525">
      <gml:directedNode orientation="-" xlink:href="#414"/>
      <gml:directedNode orientation="+" xlink:href="#415"/>
    </gml:Edge>
    <gml:Edge gml:id="1526">
      <gml:directedNode orientation="-" xlink:href="#415"/>
      <gml:directedNode orientation="+" xlink:href="#410"/>
    </gml:Edge>
    <gml:Edge gml:id="1527">
      <gml:directedNode orientation="-" xlink:href="#409"/>
      <gml:directedNode orientation="+" xlink:href="#414"/>
    </gml:Edge>
    <gml:Edge gml:id="1528">
      <gml:directedNode orientation="-" xlink:href="#416"/>
      <gml:directedNode orientation="+" xlink:href="#417"/>
    </gml:Edge>
    <gml:Edge gml:id="1529">
      <gml:directedNode orientation="-" xlink:href="#417"/>
      <gml:directedNode orientation="+" xlink:href="#418"/>
    </gml:Edge>
    <gml:Edge gml:id="1530">
      <gml:directedNode orientation="-" xlink:href="#418"/>
      <gml:directedNode orientation="+" xlink:href="#419"/>
    </gml:Edge>
    <gml:Edge gml:id="1531">
      <gml:directedNode orientation="-" xlink:href="#419"/>
      <gml:directedNode orientation="+" xlink:href="#420"/>
    </gml:Edge>
    <gml:Edge gml:id="1532">
      <gml:directedNode orientation="-" xlink:href="#420"/>
      <gml:directedNode orientation="+" xlink:href="#421"/>
    </gml:Edge>
    <gml:Edge gml:id="1533">
      <gml:directedNode orientation="-" xlink:href="#421"/>
      <gml:directedNode orientation="+" xlink:href="#416"/>
    </gml:Edge>
    <gml:Edge gml:id="1534">
      <gml:directedNode orientation="-" xlink:href="#422"/>
      <gml:directedNode orientation="+" xlink:href="#423"/>
    </gml:Edge>
    <gml:Edge gml:id="1535">
      <gml:directedNode orientation="-" xlink:href="#423"/>
      <gml:directedNode orientation="+" xlink:href="#418"/>
    </gml:Edge>
    <gml:Edge gml:id="1536">
      <gml:directedNode orientation="-" xlink:href="#417"/>
      <gml:directedNode orientation="+" xlink:href="#422"/>
    </gml:Edge>
    <gml:Edge gml:id="1537">
      <gml:directedNode orientation="-" xlink:href="#424"/>
      <gml:directedNode orientation="+" xlink:href="#425"/>
    </gml:Edge>
    <gml:Edge gml:id="1538">
      <gml:directedNode orientation="-" xlink:href="#425"/>
      <gml:directedNode orientation="+" xlink:href="#426"/>
    </gml:Edge>
    <gml:Edge gml:id="1539">
      <gml:directedNode orientation="-" xlink:href="#426"/>
      <gml:directedNode orientation="+" xlink:href="#427"/>
    </gml:Edge>
    <gml:Edge gml:id="1540">
      <gml:directedNode orientation="-" xlink:href="#427"/>
      <gml:directedNode orientation="+" xlink:href="#428"/>
    </gml:Edge>
    <gml:Edge gml:id="1541">
      <gml:directedNode orientation="-" xlink:href="#428"/>
      <gml:directedNode orientation="+" xlink:href="#429"/>
    </gml:Edge>
    <gml:Edge gml:id="1542">
      <gml:directedNode orientation="-" xlink:href="#429"/>
      <gml:directedNode orientation="+" xlink:href="#424"/>
    </gml:Edge>
    <gml:Edge gml:id="1543">
      <gml:directedNode orientation="-" xlink:href="#427"/>
      <gml:directedNode orientation="+" xlink:href="#430"/>
    </gml:Edge>
    <gml:Edge gml:id="1544">
      <gml:directedNode orientation="-" xlink:href="#430"/>
      <gml:directedNode orientation="+" xlink:href="#431"/>
    </gml:Edge>
    <gml:Edge gml:id="1545">
      <gml:directedNode orientation="-" xlink:href="#431"/>
      <gml:directedNode orientation="+" xlink:href="#428"/>
    </gml:Edge>
    <gml:Edge gml:id="1546">
      <gml:directedNode orientation="-" xlink:href="#432"/>
      <gml:directedNode orientation="+" xlink:href="#433"/>
    </gml:Edge>
    <gml:Edge gml:id="1547">
      <gml:directedNode orientation="-" xlink:href="#433"/>
      <gml:directedNode orientation="+" xlink:href="#434"/>
    </gml:Edge>
    <gml:Edge gml:id="1548">
      <gml:directedNode orientation="-" xlink:href="#434"/>
      <gml:directedNode orientation="+" xlink:href="#435"/>
    </gml:Edge>
    <gml:Edge gml:id="1549">
      <gml:directedNode orientation="-" xlink:href="#435"/>
      <gml:directedNode orientation="+" xlink:href="#436"/>
    </gml:Edge>
    <gml:Edge gml:id="1550">
      <gml:directedNode orientation="-" xlink:href="#436"/>
      <gml:directedNode orientation="+" xlink:href="#437"/>
    </gml:Edge>
    <gml:Edge gml:id="1551">
      <gml:directedNode orientation="-" xlink:href="#437"/>
      <gml:directedNode orientation="+" xlink:href="#432"/>
    </gml:Edge>
    <gml:Edge gml:id="1552">
      <gml:directedNode orientation="-" xlink:href="#438"/>
      <gml:directedNode orientation="+" xlink:href="#439"/>
    </gml:Edge>
    <gml:Edge gml:id="1553">
      <gml:directedNode orientation="-" xlink:href="#439"/>
      <gml:directedNode orientation="+" xlink:href="#434"/>
    </gml:Edge>
    <gml:Edge gml:id="1554">
      <gml:directedNode orientation="-" xlink:href="#433"/>
      <gml:directedNode orientation="+" xlink:href="#438"/>
    </gml:Edge>
    <gml:Edge gml:id="1555">
      <gml:directedNode orientation="-" xlink:href="#440"/>
      <gml:directedNode orientation="+" xlink:href="#441"/>
    </gml:Edge>
    <gml:Edge gml:id="1556">
      <gml:directedNode orientation="-" xlink:href="#441"/>
      <gml:directedNode orientation="+" xlink:href="#442"/>
    </gml:Edge>
    <gml:Edge gml:id="1557">
      <gml:directedNode orientation="-" xlink:href="#442"/>
      <gml:directedNode orientation="+" xlink:href="#443"/>
    </gml:Edge>
    <gml:Edge gml:id="1558">
      <gml:directedNode orientation="-" xlink:href="#443"/>
      <gml:directedNode orientation="+" xlink:href="#444"/>
    </gml:Edge>
    <gml:Edge gml:id="1559">
      <gml:directedNode orientation="-" xlink:href="#444"/>
      <gml:directedNode orientation="+" xlink:href="#445"/>
    </gml:Edge>
    <gml:Edge gml:id="1560">
      <gml:directedNode orientation="-" xlink:href="#445"/>
      <gml:directedNode orientation="+" xlink:href="#440"/>
    </gml:Edge>
    <gml:Edge gml:id="1561">
      <gml:directedNode orientation="-" xlink:href="#446"/>
      <gml:directedNode orientation="+" xlink:href="#447"/>
    </gml:Edge>
    <gml:Edge gml:id="1562">
      <gml:directedNode orientation="-" xlink:href="#447"/>
      <gml:directedNode orientation="+" xlink:href="#442"/>
    </gml:Edge>
    <gml:Edge gml:id="1563">
      <gml:directedNode orientation="-" xlink:href="#441"/>
      <gml:directedNode orientation="+" xlink:href="#446"/>
    </gml:Edge>
    <gml:Edge gml:id="1564">
      <gml:directedNode orientation="-" xlink:href="#448"/>
      <gml:directedNode orientation="+" xlink:href="#449"/>
    </gml:Edge>
    <gml:Edge gml:id="1565">
      <gml:directedNode orientation="-" xlink:href="#449"/>
      <gml:directedNode orientation="+" xlink:href="#450"/>
    </gml:Edge>
    <gml:Edge gml:id="1566">
      <gml:directedNode orientation="-" xlink:href="#450"/>
      <gml:directedNode orientation="+" xlink:href="#451"/>
    </gml:Edge>
    <gml:Edge gml:id="1567">
      <gml:directedNode orientation="-" xlink:href="#451"/>
      <gml:directedNode orientation="+" xlink:href="#452"/>
    </gml:Edge>
    <gml:Edge gml:id="1568">
      <gml:directedNode orientation="-" xlink:href="#452"/>
      <gml:directedNode orientation="+" xlink:href="#453"/>
    </gml:Edge>
    <gml:Edge gml:id="1569">
      <gml:directedNode orientation="-" xlink:href="#453"/>
      <gml:directedNode orientation="+" xlink:href="#448"/>
    </gml:Edge>
    <gml:Edge gml:id="1570">
      <gml:directedNode orientation="-" xlink:href="#451"/>
      <gml:directedNode orientation="+" xlink:href="#454"/>
    </gml:Edge>
    <gml:Edge gml:id="1571">
      <gml:directedNode orientation="-" xlink:href="#454"/>
      <gml:directedNode orientation="+" xlink:href="#455"/>
    </gml:Edge>
    <gml:Edge gml:id="1572">
      <gml:directedNode orientation="-" xlink:href="#455"/>
      <gml:directedNode orientation="+" xlink:href="#452"/>
    </gml:Edge>
    <gml:Edge gml:id="1573">
      <gml:directedNode orientation="-" xlink:href="#456"/>
      <gml:directedNode orientation="+" xlink:href="#457"/>
    </gml:Edge>
    <gml:Edge gml:id="1574">
      <gml:directedNode orientation="-" xlink:href="#457"/>
      <gml:directedNode orientation="+" xlink:href="#458"/>
    </gml:Edge>
    <gml:Edge gml:id="1575">
      <gml:directedNode orientation="-" xlink:href="#458"/>
      <gml:directedNode orientation="+" xlink:href="#459"/>
    </gml:Edge>
    <gml:Edge gml:id="1576">
      <gml:directedNode orientation="-" xlink:href="#459"/>
      <gml:directedNode orientation="+" xlink:href="#460"/>
    </gml:Edge>
    <gml:Edge gml:id="1577">
      <gml:directedNode orientation="-" xlink:href="#460"/>
      <gml:directedNode orientation="+" xlink:href="#461"/>
    </gml:Edge>
    <gml:Edge gml:id="1578">
      <gml:directedNode orientation="-" xlink:href="#461"/>
      <gml:directedNode orientation="+" xlink:href="#456"/>
    </gml:Edge>
    <gml:Edge gml:id="1579">
      <gml:directedNode orientation="-" xlink:href="#462"/>
      <gml:directedNode orientation="+" xlink:href="#463"/>
    </gml:Edge>
    <gml:Edge gml:id="1580">
      <gml:directedNode orientation="-" xlink:href="#463"/>
      <gml:directedNode orientation="+" xlink:href="#458"/>
    </gml:Edge>
    <gml:Edge gml:id="1581">
      <gml:directedNode orientation="-" xlink:href="#457"/>
      <gml:directedNode orientation="+" xlink:href="#462"/>
    </gml:Edge>
    <gml:Edge gml:id="1582">
      <gml:directedNode orientation="-" xlink:href="#464"/>
      <gml:directedNode orientation="+" xlink:href="#465"/>
    </gml:Edge>
    <gml:Edge gml:id="1583">
      <gml:directedNode orientation="-" xlink:href="#465"/>
      <gml:directedNode orientation="+" xlink:href="#466"/>
    </gml:Edge>
    <gml:Edge gml:id="1584">
      <gml:directedNode orientation="-" xlink:href="#466"/>
      <gml:directedNode orientation="+" xlink:href="#467"/>
    </gml:Edge>
    <gml:Edge gml:id="1585">
      <gml:directedNode orientation="-" xlink:href="#467"/>
      <gml:directedNode orientation="+" xlink:href="#468"/>
    </gml:Edge>
    <gml:Edge gml:id="1586">
      <gml:directedNode orientation="-" xlink:href="#468"/>
      <gml:directedNode orientation="+" xlink:href="#469"/>
    </gml:Edge>
    <gml:Edge gml:id="1587">
      <gml:directedNode orientation="-" xlink:href="#469"/>
      <gml:directedNode orientation="+" xlink:href="#464"/>
    </gml:Edge>
    <gml:Edge gml:id="1588">
      <gml:directedNode orientation="-" xlink:href="#470"/>
      <gml:directedNode orientation="+" xlink:href="#471"/>
    </gml:Edge>
    <gml:Edge gml:id="1589">
      <gml:directedNode orientation="-" xlink:href="#471"/>
      <gml:directedNode orientation="+" xlink:href="#466"/>
    </gml:Edge>
    <gml:Edge gml:id="1590">
      <gml:directedNode orientation="-" xlink:href="#465"/>
      <gml:directedNode orientation="+" xlink:href="#470"/>
    </gml:Edge>
    <gml:Edge gml:id="1591">
      <gml:directedNode orientation="-" xlink:href="#472"/>
      <gml:directedNode orientation="+" xlink:href="#473"/>
    </gml:Edge>
    <gml:Edge gml:id="1592">
      <gml:directedNode orientation="-" xlink:href="#473"/>
      <gml:directedNode orientation="+" xlink:href="#474"/>
    </gml:Edge>
    <gml:Edge gml:id="1593">
      <gml:directedNode orientation="-" xlink:href="#474"/>
      <gml:directedNode orientation="+" xlink:href="#475"/>
    </gml:Edge>
    <gml:Edge gml:id="1594">
      <gml:directedNode orientation="-" xlink:href="#475"/>
      <gml:directedNode orientation="+" xlink:href="#476"/>
    </gml:Edge>
    <gml:Edge gml:id="1595">
      <gml:directedNode orientation="-" xlink:href="#476"/>
      <gml:directedNode orientation="+" xlink:href="#477"/>
    </gml:Edge>
    <gml:Edge gml:id="1596">
      <gml:directedNode orientation="-" xlink:href="#477"/>
      <gml:directedNode orientation="+" xlink:href="#472"/>
    </gml:Edge>
    <gml:Edge gml:id="1597">
      <gml:directedNode orientation="-" xlink:href="#475"/>
      <gml:directedNode orientation="+" xlink:href="#478"/>
    </gml:Edge>
    <gml:Edge gml:id="1598">
      <gml:directedNode orientation="-" xlink:href="#478"/>
      <gml:directedNode orientation="+" xlink:href="#479"/>
    </gml:Edge>
    <gml:Edge gml:id="1599">
      <gml:directedNode orientation="-" xlink:href="#479"/>
      <gml:directedNode orientation="+" xlink:href="#476"/>
    </gml:Edge>
    <gml:Edge gml:id="1600">
      <gml:directedNode orientation="-" xlink:href="#480"/>
      <gml:directedNode orientation="+" xlink:href="#481"/>
    </gml:Edge>
    <gml:Edge gml:id="1601">
      <gml:directedNode orientation="-" xlink:href="#481"/>
      <gml:directedNode orientation="+" xlink:href="#482"/>
    </gml:Edge>
    <gml:Edge gml:id="1602">
      <gml:directedNode orientation="-" xlink:href="#482"/>
      <gml:directedNode orientation="+" xlink:href="#483"/>
    </gml:Edge>
    <gml:Edge gml:id="1603">
      <gml:directedNode orientation="-" xlink:href="#483"/>
      <gml:directedNode orientation="+" xlink:href="#484"/>
    </gml:Edge>
    <gml:Edge gml:id="1604">
      <gml:directedNode orientation="-" xlink:href="#484"/>
      <gml:directedNode orientation="+" xlink:href="#485"/>
    </gml:Edge>
    <gml:Edge gml:id="1605">
      <gml:directedNode orientation="-" xlink:href="#485"/>
      <gml:directedNode orientation="+" xlink:href="#480"/>
    </gml:Edge>
    <gml:Edge gml:id="1606">
      <gml:directedNode orientation="-" xlink:href="#486"/>
      <gml:directedNode orientation="+" xlink:href="#487"/>
    </gml:Edge>
    <gml:Edge gml:id="1607">
      <gml:directedNode orientation="-" xlink:href="#487"/>
      <gml:directedNode orientation="+" xlink:href="#482"/>
    </gml:Edge>
    <gml:Edge gml:id="1608">
      <gml:directedNode orientation="-" xlink:href="#481"/>
      <gml:directedNode orientation="+" xlink:href="#486"/>
    </gml:Edge>
    <gml:Edge gml:id="1609">
      <gml:directedNode orientation="-" xlink:href="#488"/>
      <gml:directedNode orientation="+" xlink:href="#489"/>
    </gml:Edge>
    <gml:Edge gml:id="1610">
      <gml:directedNode orientation="-" xlink:href="#489"/>
      <gml:directedNode orientation="+" xlink:href="#490"/>
    </gml:Edge>
    <gml:Edge gml:id="1611">
      <gml:directedNode orientation="-" xlink:href="#490"/>
      <gml:directedNode orientation="+" xlink:href="#491"/>
    </gml:Edge>
    <gml:Edge gml:id="1612">
      <gml:directedNode orientation="-" xlink:href="#491"/>
      <gml:directedNode orientation="+" xlink:href="#492"/>
    </gml:Edge>
    <gml:Edge gml:id="1613">
      <gml:directedNode orientation="-" xlink:href="#492"/>
      <gml:directedNode orientation="+" xlink:href="#493"/>
    </gml:Edge>
    <gml:Edge gml:id="1614">
      <gml:directedNode orientation="-" xlink:href="#493"/>
      <gml:directedNode orientation="+" xlink:href="#488"/>
    </gml:Edge>
    <gml:Edge gml:id="1615">
      <gml:directedNode orientation="-" xlink:href="#494"/>
      <gml:directedNode orientation="+" xlink:href="#495"/>
    </gml:Edge>
    <gml:Edge gml:id="1616">
      <gml:directedNode orientation="-" xlink:href="#495"/>
      <gml:directedNode orientation="+" xlink:href="#490"/>
    </gml:Edge>
    <gml:Edge gml:id="1617">
      <gml:directedNode orientation="-" xlink:href="#489"/>
      <gml:directedNode orientation="+" xlink:href="#494"/>
    </gml:Edge>
    <gml:Edge gml:id="1618">
      <gml:directedNode orientation="-" xlink:href="#496"/>
      <gml:directedNode orientation="+" xlink:href="#497"/>
    </gml:Edge>
    <gml:Edge gml:id="1619">
      <gml:directedNode orientation="-" xlink:href="#497"/>
      <gml:directedNode orientation="+" xlink:href="#498"/>
    </gml:Edge>
    <gml:Edge gml:id="1620">
      <gml:directedNode orientation="-" xlink:href="#498"/>
      <gml:directedNode orientation="+" xlink:href="#499"/>
    </gml:Edge>
    <gml:Edge gml:id="1621">
      <gml:directedNode orientation="-" xlink:href="#499"/>
      <gml:directedNode orientation="+" xlink:href="#500"/>
    </gml:Edge>
    <gml:Edge gml:id="1622">
      <gml:directedNode orientation="-" xlink:href="#500"/>
      <gml:directedNode orientation="+" xlink:href="#501"/>
    </gml:Edge>
    <gml:Edge gml:id="1623">
      <gml:directedNode orientation="-" xlink:href="#501"/>
      <gml:directedNode orientation="+" xlink:href="#496"/>
    </gml:Edge>
    <gml:Edge gml:id="1624">
      <gml:directedNode orientation="-" xlink:href="#499"/>
      <gml:directedNode orientation="+" xlink:href="#502"/>
    </gml:Edge>
    <gml:Edge gml:id="1625">
      <gml:directedNode orientation="-" xlink:href="#502"/>
      <gml:directedNode orientation="+" xlink:href="#503"/>
    </gml:Edge>
    <gml:Edge gml:id="1626">
      <gml:directedNode orientation="-" xlink:href="#503"/>
      <gml:directedNode orientation="+" xlink:href="#500"/>
    </gml:Edge>
    <gml:Edge gml:id="1627">
      <gml:directedNode orientation="-" xlink:href="#504"/>
      <gml:directedNode orientation="+" xlink:href="#505"/>
    </gml:Edge>
    <gml:Edge gml:id="1628">
      <gml:directedNode orientation="-" xlink:href="#505"/>
      <gml:directedNode orientation="+" xlink:href="#506"/>
    </gml:Edge>
    <gml:Edge gml:id="1629">
      <gml:directedNode orientation="-" xlink:href="#506"/>
      <gml:directedNode orientation="+" xlink:href="#507"/>
    </gml:Edge>
    <gml:Edge gml:id="1630">
      <gml:directedNode orientation="-" xlink:href="#507"/>
      <gml:directedNode orientation="+" xlink:href="#508"/>
    </gml:Edge>
    <gml:Edge gml:id="1631">
      <gml:directedNode orientation="-" xlink:href="#508"/>
      <gml:directedNode orientation="+" xlink:href="#509"/>
    </gml:Edge>
    <gml:Edge gml:id="1632">
      <gml:directedNode orientation="-" xlink:href="#509"/>
      <gml:directedNode orientation="+" xlink:href="#504"/>
    </gml:Edge>
    <gml:Edge gml:id="1633">
      <gml:directedNode orientation="-" xlink:href="#510"/>
      <gml:directedNode orientation="+" xlink:href="#511"/>
    </gml:Edge>
    <gml:Edge gml:id="1634">
      <gml:directedNode orientation="-" xlink:href="#511"/>
      <gml:directedNode orientation="+" xlink:href="#506"/>
    </gml:Edge>
    <gml:Edge gml:id="1635">
      <gml:directedNode orientation="-" xlink:href="#505"/>
      <gml:directedNode orientation="+" xlink:href="#510"/>
    </gml:Edge>
    <gml:Edge gml:id="1636">
      <gml:directedNode orientation="-" xlink:href="#512"/>
      <gml:directedNode orientation="+" xlink:href="#513"/>
    </gml:Edge>
    <gml:Edge gml:id="1637">
      <gml:directedNode orientation="-" xlink:href="#513"/>
      <gml:directedNode orientation="+" xlink:href="#514"/>
    </gml:Edge>
    <gml:Edge gml:id="1638">
      <gml:directedNode orientation="-" xlink:href="#514"/>
      <gml:directedNode orientation="+" xlink:href="#515"/>
    </gml:Edge>
    <gml:Edge gml:id="1639">
      <gml:directedNode orientation="-" xlink:href="#515"/>
      <gml:directedNode orientation="+" xlink:href="#516"/>
    </gml:Edge>
    <gml:Edge gml:id="1640">
      <gml:directedNode orientation="-" xlink:href="#516"/>
      <gml:directedNode orientation="+" xlink:href="#517"/>
    </gml:Edge>
    <gml:Edge gml:id="1641">
      <gml:directedNode orientation="-" xlink:href="#517"/>
      <gml:directedNode orientation="+" xlink:href="#512"/>
    </gml:Edge>
    <gml:Edge gml:id="1642">
      <gml:directedNode orientation="-" xlink:href="#518"/>
      <gml:directedNode orientation="+" xlink:href="#519"/>
    </gml:Edge>
    <gml:Edge gml:id="1643">
      <gml:directedNode orientation="-" xlink:href="#519"/>
      <gml:directedNode orientation="+" xlink:href="#514"/>
    </gml:Edge>
    <gml:Edge gml:id="1644">
      <gml:directedNode orientation="-" xlink:href="#513"/>
      <gml:directedNode orientation="+" xlink:href="#518"/>
    </gml:Edge>
    <gml:Edge gml:id="1645">
      <gml:directedNode orientation="-" xlink:href="#520"/>
      <gml:directedNode orientation="+" xlink:href="#521"/>
    </gml:Edge>
    <gml:Edge gml:id="1646">
      <gml:directedNode orientation="-" xlink:href="#521"/>
      <gml:directedNode orientation="+" xlink:href="#522"/>
    </gml:Edge>
    <gml:Edge gml:id="1647">
      <gml:directedNode orientation="-" xlink:href="#522"/>
      <gml:directedNode orientation="+" xlink:href="#523"/>
    </gml:Edge>
    <gml:Edge gml:id="1648">
      <gml:directedNode orientation="-" xlink:href="#523"/>
      <gml:directedNode orientation="+" xlink:href="#524"/>
    </gml:Edge>
    <gml:Edge gml:id="1649">
      <gml:directedNode orientation="-" xlink:href="#524"/>
      <gml:directedNode orientation="+" xlink:href="#525"/>
    </gml:Edge>
    <gml:Edge gml:id="1650">
      <gml:directedNode orientation="-" xlink:href="#525"/>
      <gml:directedNode orientation="+" xlink:href="#520"/>
    </gml:Edge>
    <gml:Edge gml:id="1651">
      <gml:directedNode orientation="-" xlink:href="#523"/>
      <gml:directedNode orientation="+" xlink:href="#526"/>
    </gml:Edge>
    <gml:Edge gml:id="1652">
      <gml:directedNode orientation="-" xlink:href="#526"/>
      <gml:directedNode orientation="+" xlink:href="#527"/>
    </gml:Edge>
    <gml:Edge gml:id="1653">
      <gml:directedNode orientation="-" xlink:href="#527"/>
      <gml:directedNode orientation="+" xlink:href="#524"/>
    </gml:Edge>
    <gml:Edge gml:id="1654">
      <gml:directedNode orientation="-" xlink:href="#528"/>
      <gml:directedNode orientation="+" xlink:href="#529"/>
    </gml:Edge>
    <gml:Edge gml:id="1655">
      <gml:directedNode orientation="-" xlink:href="#529"/>
      <gml:directedNode orientation="+" xlink:href="#530"/>
    </gml:Edge>
    <gml:Edge gml:id="1656">
      <gml:directedNode orientation="-" xlink:href="#530"/>
      <gml:directedNode orientation="+" xlink:href="#531"/>
    </gml:Edge>
    <gml:Edge gml:id="1657">
      <gml:directedNode orientation="-" xlink:href="#531"/>
      <gml:directedNode orientation="+" xlink:href="#532"/>
    </gml:Edge>
    <gml:Edge gml:id="1658">
      <gml:directedNode orientation="-" xlink:href="#532"/>
      <gml:directedNode orientation="+" xlink:href="#533"/>
    </gml:Edge>
    <gml:Edge gml:id="1659">
      <gml:directedNode orientation="-" xlink:href="#533"/>
      <gml:directedNode orientation="+" xlink:href="#528"/>
    </gml:Edge>
    <gml:Edge gml:id="1660">
      <gml:directedNode orientation="-" xlink:href="#534"/>
      <gml:directedNode orientation="+" xlink:href="#535"/>
    </gml:Edge>
    <gml:Edge gml:id="1661">
      <gml:directedNode orientation="-" xlink:href="#535"/>
      <gml:directedNode orientation="+" xlink:href="#530"/>
    </gml:Edge>
    <gml:Edge gml:id="1662">
      <gml:directedNode orientation="-" xlink:href="#529"/>
      <gml:directedNode orientation="+" xlink:href="#534"/>
    </gml:Edge>
    <gml:Edge gml:id="1663">
      <gml:directedNode orientation="-" xlink:href="#536"/>
      <gml:directedNode orientation="+" xlink:href="#537"/>
    </gml:Edge>
    <gml:Edge gml:id="1664">
      <gml:directedNode orientation="-" xlink:href="#537"/>
      <gml:directedNode orientation="+" xlink:href="#538"/>
    </gml:Edge>
    <gml:Edge gml:id="1665">
      <gml:directedNode orientation="-" xlink:href="#538"/>
      <gml:directedNode orientation="+" xlink:href="#539"/>
    </gml:Edge>
    <gml:Edge gml:id="1666">
      <gml:directedNode orientation="-" xlink:href="#539"/>
      <gml:directedNode orientation="+" xlink:href="#540"/>
    </gml:Edge>
    <gml:Edge gml:id="1667">
      <gml:directedNode orientation="-" xlink:href="#540"/>
      <gml:directedNode orientation="+" xlink:href="#541"/>
    </gml:Edge>
    <gml:Edge gml:id="1668">
      <gml:directedNode orientation="-" xlink:href="#541"/>
      <gml:directedNode orientation="+" xlink:href="#536"/>
    </gml:Edge>
    <gml:Edge gml:id="1669">
      <gml:directedNode orientation="-" xlink:href="#542"/>
      <gml:directedNode orientation="+" xlink:href="#543"/>
    </gml:Edge>
    <gml:Edge gml:id="1670">
      <gml:directedNode orientation="-" xlink:href="#543"/>
      <gml:directedNode orientation="+" xlink:href="#538"/>
    </gml:Edge>
    <gml:Edge gml:id="1671">
      <gml:directedNode orientation="-" xlink:href="#537"/>
      <gml:directedNode orientation="+" xlink:href="#542"/>
    </gml:Edge>
    <gml:Edge gml:id="1672">
      <gml:directedNode orientation="-" xlink:href="#544"/>
      <gml:directedNode orientation="+" xlink:href="#545"/>
    </gml:Edge>
    <gml:Edge gml:id="1673">
      <gml:directedNode orientation="-" xlink:href="#545"/>
      <gml:directedNode orientation="+" xlink:href="#546"/>
    </gml:Edge>
    <gml:Edge gml:id="1674">
      <gml:directedNode orientation="-" xlink:href="#546"/>
      <gml:directedNode orientation="+" xlink:href="#547"/>
    </gml:Edge>
    <gml:Edge gml:id="1675">
      <gml:directedNode orientation="-" xlink:href="#547"/>
      <gml:directedNode orientation="+" xlink:href="#548"/>
    </gml:Edge>
    <gml:Edge gml:id="1676">
      <gml:directedNode orientation="-" xlink:href="#548"/>
      <gml:directedNode orientation="+" xlink:href="#549"/>
    </gml:Edge>
    <gml:Edge gml:id="1677">
      <gml:directedNode orientation="-" xlink:href="#549"/>
      <gml:directedNode orientation="+" xlink:href="#544"/>
    </gml:Edge>
    <gml:Edge gml:id="1678">
      <gml:directedNode orientation="-" xlink:href="#547"/>
      <gml:directedNode orientation="+" xlink:href="#550"/>
    </gml:Edge>
    <gml:Edge gml:id="1679">
      <gml:directedNode orientation="-" xlink:href="#550"/>
      <gml:directedNode orientation="+" xlink:href="#551"/>
    </gml:Edge>
    <gml:Edge gml:id="1680">
      <gml:directedNode orientation="-" xlink:href="#551"/>
      <gml:directedNode orientation="+" xlink:href="#548"/>
    </gml:Edge>
    <gml:Edge gml:id="1681">
      <gml:directedNode orientation="-" xlink:href="#552"/>
      <gml:directedNode orientation="+" xlink:href="#553"/>
    </gml:Edge>
    <gml:Edge gml:id="1682">
      <gml:directedNode orientation="-" xlink:href="#553"/>
      <gml:directedNode orientation="+" xlink:href="#554"/>
    </gml:Edge>
    <gml:Edge gml:id="1683">
      <gml:directedNode orientation="-" xlink:href="#554"/>
      <gml:directedNode orientation="+" xlink:href="#555"/>
    </gml:Edge>
    <gml:Edge gml:id="1684">
      <gml:directedNode orientation="-" xlink:href="#555"/>
      <gml:directedNode orientation="+" xlink:href="#556"/>
    </gml:Edge>
    <gml:Edge gml:id="1685">
      <gml:directedNode orientation="-" xlink:href="#556"/>
      <gml:directedNode orientation="+" xlink:href="#557"/>
    </gml:Edge>
    <gml:Edge gml:id="1686">
      <gml:directedNode orientation="-" xlink:href="#557"/>
      <gml:directedNode orientation="+" xlink:href="#552"/>
    </gml:Edge>
    <gml:Edge gml:id="1687">
      <gml:directedNode orientation="-" xlink:href="#558"/>
      <gml:directedNode orientation="+" xlink:href="#559"/>
    </gml:Edge>
    <gml:Edge gml:id="1688">
      <gml:directedNode orientation="-" xlink:href="#559"/>
      <gml:directedNode orientation="+" xlink:href="#554"/>
    </gml:Edge>
    <gml:Edge gml:id="1689">
      <gml:directedNode orientation="-" xlink:href="#553"/>
      <gml:directedNode orientation="+" xlink:href="#558"/>
    </gml:Edge>
    <gml:Edge gml:id="1690">
      <gml:directedNode orientation="-" xlink:href="#560"/>
      <gml:directedNode orientation="+" xlink:href="#561"/>
    </gml:Edge>
    <gml:Edge gml:id="1691">
      <gml:directedNode orientation="-" xlink:href="#561"/>
      <gml:directedNode orientation="+" xlink:href="#562"/>
    </gml:Edge>
    <gml:Edge gml:id="1692">
      <gml:directedNode orientation="-" xlink:href="#562"/>
      <gml:directedNode orientation="+" xlink:href="#563"/>
    </gml:Edge>
    <gml:Edge gml:id="1693">
      <gml:directedNode orientation="-" xlink:href="#563"/>
      <gml:directedNode orientation="+" xlink:href="#564"/>
    </gml:Edge>
    <gml:Edge gml:id="1694">
      <gml:directedNode orientation="-" xlink:href="#564"/>
      <gml:directedNode orientation="+" xlink:href="#565"/>
    </gml:Edge>
    <gml:Edge gml:id="1695">
      <gml:directedNode orientation="-" xlink:href="#565"/>
      <gml:directedNode orientation="+" xlink:href="#560"/>
    </gml:Edge>
    <gml:Edge gml:id="1696">
      <gml:directedNode orientation="-" xlink:href="#566"/>
      <gml:directedNode orientation="+" xlink:href="#567"/>
    </gml:Edge>
    <gml:Edge gml:id="1697">
      <gml:directedNode orientation="-" xlink:href="#567"/>
      <gml:directedNode orientation="+" xlink:href="#562"/>
    </gml:Edge>
    <gml:Edge gml:id="1698">
      <gml:directedNode orientation="-" xlink:href="#561"/>
      <gml:directedNode orientation="+" xlink:href="#566"/>
    </gml:Edge>
    <gml:Edge gml:id="1699">
      <gml:directedNode orientation="-" xlink:href="#568"/>
      <gml:directedNode orientation="+" xlink:href="#569"/>
    </gml:Edge>
    <gml:Edge gml:id="1700">
      <gml:directedNode orientation="-" xlink:href="#569"/>
      <gml:directedNode orientation="+" xlink:href="#570"/>
    </gml:Edge>
    <gml:Edge gml:id="1701">
      <gml:directedNode orientation="-" xlink:href="#570"/>
      <gml:directedNode orientation="+" xlink:href="#571"/>
    </gml:Edge>
    <gml:Edge gml:id="1702">
      <gml:directedNode orientation="-" xlink:href="#571"/>
      <gml:directedNode orientation="+" xlink:href="#572"/>
    </gml:Edge>
    <gml:Edge gml:id="1703">
      <gml:directedNode orientation="-" xlink:href="#572"/>
      <gml:directedNode orientation="+" xlink:href="#573"/>
    </gml:Edge>
    <gml:Edge gml:id="1704">
      <gml:directedNode orientation="-" xlink:href="#573"/>
      <gml:directedNode orientation="+" xlink:href="#568"/>
    </gml:Edge>
    <gml:Edge gml:id="1705">
      <gml:directedNode orientation="-" xlink:href="#571"/>
      <gml:directedNode orientation="+" xlink:href="#574"/>
    </gml:Edge>
    <gml:Edge gml:id="1706">
      <gml:directedNode orientation="-" xlink:href="#574"/>
      <gml:directedNode orientation="+" xlink:href="#575"/>
    </gml:Edge>
    <gml:Edge gml:id="1707">
      <gml:directedNode orientation="-" xlink:href="#575"/>
      <gml:directedNode orientation="+" xlink:href="#572"/>
    </gml:Edge>
    <gml:Edge gml:id="1708">
      <gml:directedNode orientation="-" xlink:href="#576"/>
      <gml:directedNode orientation="+" xlink:href="#577"/>
    </gml:Edge>
    <gml:Edge gml:id="1709">
      <gml:directedNode orientation="-" xlink:href="#577"/>
      <gml:directedNode orientation="+" xlink:href="#578"/>
    </gml:Edge>
    <gml:Edge gml:id="1710">
      <gml:directedNode orientation="-" xlink:href="#578"/>
      <gml:directedNode orientation="+" xlink:href="#579"/>
    </gml:Edge>
    <gml:Edge gml:id="1711">
      <gml:directedNode orientation="-" xlink:href="#579"/>
      <gml:directedNode orientation="+" xlink:href="#580"/>
    </gml:Edge>
    <gml:Edge gml:id="1712">
      <gml:directedNode orientation="-" xlink:href="#580"/>
      <gml:directedNode orientation="+" xlink:href="#581"/>
    </gml:Edge>
    <gml:Edge gml:id="1713">
      <gml:directedNode orientation="-" xlink:href="#581"/>
      <gml:directedNode orientation="+" xlink:href="#576"/>
    </gml:Edge>
    <gml:Edge gml:id="1714">
      <gml:directedNode orientation="-" xlink:href="#582"/>
      <gml:directedNode orientation="+" xlink:href="#583"/>
    </gml:Edge>
    <gml:Edge gml:id="1715">
      <gml:directedNode orientation="-" xlink:href="#583"/>
      <gml:directedNode orientation="+" xlink:href="#578"/>
    </gml:Edge>
    <gml:Edge gml:id="1716">
      <gml:directedNode orientation="-" xlink:href="#577"/>
      <gml:directedNode orientation="+" xlink:href="#582"/>
    </gml:Edge>
    <gml:Edge gml:id="1717">
      <gml:directedNode orientation="-" xlink:href="#584"/>
      <gml:directedNode orientation="+" xlink:href="#585"/>
    </gml:Edge>
    <gml:Edge gml:id="1718">
      <gml:directedNode orientation="-" xlink:href="#585"/>
      <gml:directedNode orientation="+" xlink:href="#586"/>
    </gml:Edge>
    <gml:Edge gml:id="1719">
      <gml:directedNode orientation="-" xlink:href="#586"/>
      <gml:directedNode orientation="+" xlink:href="#587"/>
    </gml:Edge>
    <gml:Edge gml:id="1720">
      <gml:directedNode orientation="-" xlink:href="#587"/>
      <gml:directedNode orientation="+" xlink:href="#588"/>
    </gml:Edge>
    <gml:Edge gml:id="1721">
      <gml:directedNode orientation="-" xlink:href="#588"/>
      <gml:directedNode orientation="+" xlink:href="#589"/>
    </gml:Edge>
    <gml:Edge gml:id="1722">
      <gml:directedNode orientation="-" xlink:href="#589"/>
      <gml:directedNode orientation="+" xlink:href="#584"/>
    </gml:Edge>
    <gml:Edge gml:id="1723">
      <gml:directedNode orientation="-" xlink:href="#590"/>
      <gml:directedNode orientation="+" xlink:href="#591"/>
    </gml:Edge>
    <gml:Edge gml:id="1724">
      <gml:directedNode orientation="-" xlink:href="#591"/>
      <gml:directedNode orientation="+" xlink:href="#586"/>
    </gml:Edge>
    <gml:Edge gml:id="1725">
      <gml:directedNode orientation="-" xlink:href="#585"/>
      <gml:directedNode orientation="+" xlink:href="#590"/>
    </gml:Edge>
    <gml:Edge gml:id="1726">
      <gml:directedNode orientation="-" xlink:href="#592"/>
      <gml:directedNode orientation="+" xlink:href="#593"/>
    </gml:Edge>
    <gml:Edge gml:id="1727">
      <gml:directedNode orientation="-" xlink:href="#593"/>
      <gml:directedNode orientation="+" xlink:href="#594"/>
    </gml:Edge>
    <gml:Edge gml:id="1728">
      <gml:directedNode orientation="-" xlink:href="#594"/>
      <gml:directedNode orientation="+" xlink:href="#595"/>
    </gml:Edge>
    <gml:Edge gml:id="1729">
      <gml:directedNode orientation="-" xlink:href="#595"/>
      <gml:directedNode orientation="+" xlink:href="#596"/>
    </gml:Edge>
    <gml:Edge gml:id="1730">
      <gml:directedNode orientation="-" xlink:href="#596"/>
      <gml:directedNode orientation="+" xlink:href="#597"/>
    </gml:Edge>
    <gml:Edge gml:id="1731">
      <gml:directedNode orientation="-" xlink:href="#597"/>
      <gml:directedNode orientation="+" xlink:href="#592"/>
    </gml:Edge>
    <gml:Edge gml:id="1732">
      <gml:directedNode orientation="-" xlink:href="#595"/>
      <gml:directedNode orientation="+" xlink:href="#598"/>
    </gml:Edge>
    <gml:Edge gml:id="1733">
      <gml:directedNode orientation="-" xlink:href="#598"/>
      <gml:directedNode orientation="+" xlink:href="#599"/>
    </gml:Edge>
    <gml:Edge gml:id="1734">
      <gml:directedNode orientation="-" xlink:href="#599"/>
      <gml:directedNode orientation="+" xlink:href="#596"/>
    </gml:Edge>
    <gml:Edge gml:id="1735">
      <gml:directedNode orientation="-" xlink:href="#600"/>
      <gml:directedNode orientation="+" xlink:href="#601"/>
    </gml:Edge>
    <gml:Edge gml:id="1736">
      <gml:directedNode orientation="-" xlink:href="#601"/>
      <gml:directedNode orientation="+" xlink:href="#602"/>
    </gml:Edge>
    <gml:Edge gml:id="1737">
      <gml:directedNode orientation="-" xlink:href="#602"/>
      <gml:directedNode orientation="+" xlink:href="#603"/>
    </gml:Edge>
    <gml:Edge gml:id="1738">
      <gml:directedNode orientation="-" xlink:href="#603"/>
      <gml:directedNode orientation="+" xlink:href="#604"/>
    </gml:Edge>
    <gml:Edge gml:id="1739">
      <gml:directedNode orientation="-" xlink:href="#604"/>
      <gml:directedNode orientation="+" xlink:href="#605"/>
    </gml:Edge>
    <gml:Edge gml:id="1740">
      <gml:directedNode orientation="-" xlink:href="#605"/>
      <gml:directedNode orientation="+" xlink:href="#600"/>
    </gml:Edge>
    <gml:Edge gml:id="1741">
      <gml:directedNode orientation="-" xlink:href="#606"/>
      <gml:directedNode orientation="+" xlink:href="#607"/>
    </gml:Edge>
    <gml:Edge gml:id="1742">
      <gml:directedNode orientation="-" xlink:href="#607"/>
      <gml:directedNode orientation="+" xlink:href="#602"/>
    </gml:Edge>
    <gml:Edge gml:id="1743">
      <gml:directedNode orientation="-" xlink:href="#601"/>
      <gml:directedNode orientation="+" xlink:href="#606"/>
    </gml:Edge>
    <gml:Edge gml:id="1744">
      <gml:directedNode orientation="-" xlink:href="#608"/>
      <gml:directedNode orientation="+" xlink:href="#609"/>
    </gml:Edge>
    <gml:Edge gml:id="1745">
      <gml:directedNode orientation="-" xlink:href="#609"/>
      <gml:directedNode orientation="+" xlink:href="#610"/>
    </gml:Edge>
    <gml:Edge gml:id="1746">
      <gml:directedNode orientation="-" xlink:href="#610"/>
      <gml:directedNode orientation="+" xlink:href="#611"/>
    </gml:Edge>
    <gml:Edge gml:id="1747">
      <gml:directedNode orientation="-" xlink:href="#611"/>
      <gml:directedNode orientation="+" xlink:href="#612"/>
    </gml:Edge>
    <gml:Edge gml:id="1748">
      <gml:directedNode orientation="-" xlink:href="#612"/>
      <gml:directedNode orientation="+" xlink:href="#613"/>
    </gml:Edge>
    <gml:Edge gml:id="1749">
      <gml:directedNode orientation="-" xlink:href="#613"/>
      <gml:directedNode orientation="+" xlink:href="#608"/>
    </gml:Edge>
    <gml:Edge gml:id="1750">
      <gml:directedNode orientation="-" xlink:href="#614"/>
      <gml:directedNode orientation="+" xlink:href="#615"/>
    </gml:Edge>
    <gml:Edge gml:id="1751">
      <gml:directedNode orientation="-" xlink:href="#615"/>
      <gml:directedNode orientation="+" xlink:href="#610"/>
    </gml:Edge>
    <gml:Edge gml:id="1752">
      <gml:directedNode orientation="-" xlink:href="#609"/>
      <gml:directedNode orientation="+" xlink:href="#614"/>
    </gml:Edge>
    <gml:Edge gml:id="1753">
      <gml:directedNode orientation="-" xlink:href="#616"/>
      <gml:directedNode orientation="+" xlink:href="#617"/>
    </gml:Edge>
    <gml:Edge gml:id="1754">
      <gml:directedNode orientation="-" xlink:href="#617"/>
      <gml:directedNode orientation="+" xlink:href="#618"/>
    </gml:Edge>
    <gml:Edge gml:id="1755">
      <gml:directedNode orientation="-" xlink:href="#618"/>
      <gml:directedNode orientation="+" xlink:href="#619"/>
    </gml:Edge>
    <gml:Edge gml:id="1756">
      <gml:directedNode orientation="-" xlink:href="#619"/>
      <gml:directedNode orientation="+" xlink:href="#620"/>
    </gml:Edge>
    <gml:Edge gml:id="1757">
      <gml:directedNode orientation="-" xlink:href="#620"/>
      <gml:directedNode orientation="+" xlink:href="#621"/>
    </gml:Edge>
    <gml:Edge gml:id="1758">
      <gml:directedNode orientation="-" xlink:href="#621"/>
      <gml:directedNode orientation="+" xlink:href="#616"/>
    </gml:Edge>
    <gml:Edge gml:id="1759">
      <gml:directedNode orientation="-" xlink:href="#619"/>
      <gml:directedNode orientation="+" xlink:href="#622"/>
    </gml:Edge>
    <gml:Edge gml:id="1760">
      <gml:directedNode orientation="-" xlink:href="#622"/>
      <gml:directedNode orientation="+" xlink:href="#623"/>
    </gml:Edge>
    <gml:Edge gml:id="1761">
      <gml:directedNode orientation="-" xlink:href="#623"/>
      <gml:directedNode orientation="+" xlink:href="#620"/>
    </gml:Edge>
    <gml:Edge gml:id="1762">
      <gml:directedNode orientation="-" xlink:href="#624"/>
      <gml:directedNode orientation="+" xlink:href="#625"/>
    </gml:Edge>
    <gml:Edge gml:id="1763">
      <gml:directedNode orientation="-" xlink:href="#625"/>
      <gml:directedNode orientation="+" xlink:href="#626"/>
    </gml:Edge>
    <gml:Edge gml:id="1764">
      <gml:directedNode orientation="-" xlink:href="#626"/>
      <gml:directedNode orientation="+" xlink:href="#627"/>
    </gml:Edge>
    <gml:Edge gml:id="1765">
      <gml:directedNode orientation="-" xlink:href="#627"/>
      <gml:directedNode orientation="+" xlink:href="#628"/>
    </gml:Edge>
    <gml:Edge gml:id="1766">
      <gml:directedNode orientation="-" xlink:href="#628"/>
      <gml:directedNode orientation="+" xlink:href="#629"/>
    </gml:Edge>
    <gml:Edge gml:id="1767">
      <gml:directedNode orientation="-" xlink:href="#629"/>
      <gml:directedNode orientation="+" xlink:href="#624"/>
    </gml:Edge>
    <gml:Edge gml:id="1768">
      <gml:directedNode orientation="-" xlink:href="#630"/>
      <gml:directedNode orientation="+" xlink:href="#631"/>
    </gml:Edge>
    <gml:Edge gml:id="1769">
      <gml:directedNode orientation="-" xlink:href="#631"/>
      <gml:directedNode orientation="+" xlink:href="#626"/>
    </gml:Edge>
    <gml:Edge gml:id="1770">
      <gml:directedNode orientation="-" xlink:href="#625"/>
      <gml:directedNode orientation="+" xlink:href="#630"/>
    </gml:Edge>
    <gml:Edge gml:id="1771">
      <gml:directedNode orientation="-" xlink:href="#632"/>
      <gml:directedNode orientation="+" xlink:href="#633"/>
    </gml:Edge>
    <gml:Edge gml:id="1772">
      <gml:directedNode orientation="-" xlink:href="#633"/>
      <gml:directedNode orientation="+" xlink:href="#634"/>
    </gml:Edge>
    <gml:Edge gml:id="1773">
      <gml:directedNode orientation="-" xlink:href="#634"/>
      <gml:directedNode orientation="+" xlink:href="#635"/>
    </gml:Edge>
    <gml:Edge gml:id="1774">
      <gml:directedNode orientation="-" xlink:href="#635"/>
      <gml:directedNode orientation="+" xlink:href="#636"/>
    </gml:Edge>
    <gml:Edge gml:id="1775">
      <gml:directedNode orientation="-" xlink:href="#636"/>
      <gml:directedNode orientation="+" xlink:href="#637"/>
    </gml:Edge>
    <gml:Edge gml:id="1776">
      <gml:directedNode orientation="-" xlink:href="#637"/>
      <gml:directedNode orientation="+" xlink:href="#632"/>
    </gml:Edge>
    <gml:Edge gml:id="1777">
      <gml:directedNode orientation="-" xlink:href="#638"/>
      <gml:directedNode orientation="+" xlink:href="#639"/>
    </gml:Edge>
    <gml:Edge gml:id="1778">
      <gml:directedNode orientation="-" xlink:href="#639"/>
      <gml:directedNode orientation="+" xlink:href="#634"/>
    </gml:Edge>
    <gml:Edge gml:id="1779">
      <gml:directedNode orientation="-" xlink:href="#633"/>
      <gml:directedNode orientation="+" xlink:href="#638"/>
    </gml:Edge>
    <gml:Edge gml:id="1780">
      <gml:directedNode orientation="-" xlink:href="#640"/>
      <gml:directedNode orientation="+" xlink:href="#641"/>
    </gml:Edge>
    <gml:Edge gml:id="1781">
      <gml:directedNode orientation="-" xlink:href="#641"/>
      <gml:directedNode orientation="+" xlink:href="#642"/>
    </gml:Edge>
    <gml:Edge gml:id="1782">
      <gml:directedNode orientation="-" xlink:href="#642"/>
      <gml:directedNode orientation="+" xlink:href="#643"/>
    </gml:Edge>
    <gml:Edge gml:id="1783">
      <gml:directedNode orientation="-" xlink:href="#643"/>
      <gml:directedNode orientation="+" xlink:href="#644"/>
    </gml:Edge>
    <gml:Edge gml:id="1784">
      <gml:directedNode orientation="-" xlink:href="#644"/>
      <gml:directedNode orientation="+" xlink:href="#645"/>
    </gml:Edge>
    <gml:Edge gml:id="1785">
      <gml:directedNode orientation="-" xlink:href="#645"/>
      <gml:directedNode orientation="+" xlink:href="#640"/>
    </gml:Edge>
    <gml:Edge gml:id="1786">
      <gml:directedNode orientation="-" xlink:href="#643"/>
      <gml:directedNode orientation="+" xlink:href="#646"/>
    </gml:Edge>
    <gml:Edge gml:id="1787">
      <gml:directedNode orientation="-" xlink:href="#646"/>
      <gml:directedNode orientation="+" xlink:href="#647"/>
    </gml:Edge>
    <gml:Edge gml:id="1788">
      <gml:directedNode orientation="-" xlink:href="#647"/>
      <gml:directedNode orientation="+" xlink:href="#644"/>
    </gml:Edge>
    <gml:Edge gml:id="1789">
      <gml:directedNode orientation="-" xlink:href="#648"/>
      <gml:directedNode orientation="+" xlink:href="#649"/>
    </gml:Edge>
    <gml:Edge gml:id="1790">
      <gml:directedNode orientation="-" xlink:href="#649"/>
      <gml:directedNode orientation="+" xlink:href="#650"/>
    </gml:Edge>
    <gml:Edge gml:id="1791">
      <gml:directedNode orientation="-" xlink:href="#650"/>
      <gml:directedNode orientation="+" xlink:href="#651"/>
    </gml:Edge>
    <gml:Edge gml:id="1792">
      <gml:directedNode orientation="-" xlink:href="#651"/>
      <gml:directedNode orientation="+" xlink:href="#652"/>
    </gml:Edge>
    <gml:Edge gml:id="1793">
      <gml:directedNode orientation="-" xlink:href="#652"/>
      <gml:directedNode orientation="+" xlink:href="#653"/>
    </gml:Edge>
    <gml:Edge gml:id="1794">
      <gml:directedNode orientation="-" xlink:href="#653"/>
      <gml:directedNode orientation="+" xlink:href="#648"/>
    </gml:Edge>
    <gml:Edge gml:id="1795">
      <gml:directedNode orientation="-" xlink:href="#654"/>
      <gml:directedNode orientation="+" xlink:href="#655"/>
    </gml:Edge>
    <gml:Edge gml:id="1796">
      <gml:directedNode orientation="-" xlink:href="#655"/>
      <gml:directedNode orientation="+" xlink:href="#650"/>
    </gml:Edge>
    <gml:Edge gml:id="1797">
      <gml:directedNode orientation="-" xlink:href="#649"/>
      <gml:directedNode orientation="+" xlink:href="#654"/>
    </gml:Edge>
    <gml:Edge gml:id="1798">
      <gml:directedNode orientation="-" xlink:href="#656"/>
      <gml:directedNode orientation="+" xlink:href="#657"/>
    </gml:Edge>
    <gml:Edge gml:id="1799">
      <gml:directedNode orientation="-" xlink:href="#657"/>
      <gml:directedNode orientation="+" xlink:href="#658"/>
    </gml:Edge>
    <gml:Edge gml:id="1800">
      <gml:directedNode orientation="-" xlink:href="#658"/>
      <gml:directedNode orientation="+" xlink:href="#659"/>
    </gml:Edge>
    <gml:Edge gml:id="1801">
      <gml:directedNode orientation="-" xlink:href="#659"/>
      <gml:directedNode orientation="+" xlink:href="#660"/>
    </gml:Edge>
    <gml:Edge gml:id="1802">
      <gml:directedNode orientation="-" xlink:href="#660"/>
      <gml:directedNode orientation="+" xlink:href="#661"/>
    </gml:Edge>
    <gml:Edge gml:id="1803">
      <gml:directedNode orientation="-" xlink:href="#661"/>
      <gml:directedNode orientation="+" xlink:href="#656"/>
    </gml:Edge>
    <gml:Edge gml:id="1804">
      <gml:directedNode orientation="-" xlink:href="#662"/>
      <gml:directedNode orientation="+" xlink:href="#663"/>
    </gml:Edge>
    <gml:Edge gml:id="1805">
      <gml:directedNode orientation="-" xlink:href="#663"/>
      <gml:directedNode orientation="+" xlink:href="#658"/>
    </gml:Edge>
    <gml:Edge gml:id="1806">
      <gml:directedNode orientation="-" xlink:href="#657"/>
      <gml:directedNode orientation="+" xlink:href="#662"/>
    </gml:Edge>
    <gml:Edge gml:id="1807">
      <gml:directedNode orientation="-" xlink:href="#664"/>
      <gml:directedNode orientation="+" xlink:href="#665"/>
    </gml:Edge>
    <gml:Edge gml:id="1808">
      <gml:directedNode orientation="-" xlink:href="#665"/>
      <gml:directedNode orientation="+" xlink:href="#666"/>
    </gml:Edge>
    <gml:Edge gml:id="1809">
      <gml:directedNode orientation="-" xlink:href="#666"/>
      <gml:directedNode orientation="+" xlink:href="#667"/>
    </gml:Edge>
    <gml:Edge gml:id="1810">
      <gml:directedNode orientation="-" xlink:href="#667"/>
      <gml:directedNode orientation="+" xlink:href="#668"/>
    </gml:Edge>
    <gml:Edge gml:id="1811">
      <gml:directedNode orientation="-" xlink:href="#668"/>
      <gml:directedNode orientation="+" xlink:href="#669"/>
    </gml:Edge>
    <gml:Edge gml:id="1812">
      <gml:directedNode orientation="-" xlink:href="#669"/>
      <gml:directedNode orientation="+" xlink:href="#664"/>
    </gml:Edge>
    <gml:Edge gml:id="1813">
      <gml:directedNode orientation="-" xlink:href="#667"/>
      <gml:directedNode orientation="+" xlink:href="#670"/>
    </gml:Edge>
    <gml:Edge gml:id="1814">
      <gml:directedNode orientation="-" xlink:href="#670"/>
      <gml:directedNode orientation="+" xlink:href="#671"/>
    </gml:Edge>
    <gml:Edge gml:id="1815">
      <gml:directedNode orientation="-" xlink:href="#671"/>
      <gml:directedNode orientation="+" xlink:href="#668"/>
    </gml:Edge>
    <gml:Edge gml:id="1816">
      <gml:directedNode orientation="-" xlink:href="#672"/>
      <gml:directedNode orientation="+" xlink:href="#673"/>
    </gml:Edge>
    <gml:Edge gml:id="1817">
      <gml:directedNode orientation="-" xlink:href="#673"/>
      <gml:directedNode orientation="+" xlink:href="#674"/>
    </gml:Edge>
    <gml:Edge gml:id="1818">
      <gml:directedNode orientation="-" xlink:href="#674"/>
      <gml:directedNode orientation="+" xlink:href="#675"/>
    </gml:Edge>
    <gml:Edge gml:id="1819">
      <gml:directedNode orientation="-" xlink:href="#675"/>
      <gml:directedNode orientation="+" xlink:href="#676"/>
    </gml:Edge>
    <gml:Edge gml:id="1820">
      <gml:directedNode orientation="-" xlink:href="#676"/>
      <gml:directedNode orientation="+" xlink:href="#677"/>
    </gml:Edge>
    <gml:Edge gml:id="1821">
      <gml:directedNode orientation="-" xlink:href="#677"/>
      <gml:directedNode orientation="+" xlink:href="#672"/>
    </gml:Edge>
    <gml:Edge gml:id="1822">
      <gml:directedNode orientation="-" xlink:href="#678"/>
      <gml:directedNode orientation="+" xlink:href="#679"/>
    </gml:Edge>
    <gml:Edge gml:id="1823">
      <gml:directedNode orientation="-" xlink:href="#679"/>
      <gml:directedNode orientation="+" xlink:href="#674"/>
    </gml:Edge>
    <gml:Edge gml:id="1824">
      <gml:directedNode orientation="-" xlink:href="#673"/>
      <gml:directedNode orientation="+" xlink:href="#678"/>
    </gml:Edge>
    <gml:Edge gml:id="1825">
      <gml:directedNode orientation="-" xlink:href="#680"/>
      <gml:directedNode orientation="+" xlink:href="#681"/>
    </gml:Edge>
    <gml:Edge gml:id="1826">
      <gml:directedNode orientation="-" xlink:href="#681"/>
      <gml:directedNode orientation="+" xlink:href="#682"/>
    </gml:Edge>
    <gml:Edge gml:id="1827">
      <gml:directedNode orientation="-" xlink:href="#682"/>
      <gml:directedNode orientation="+" xlink:href="#683"/>
    </gml:Edge>
    <gml:Edge gml:id="1828">
      <gml:directedNode orientation="-" xlink:href="#683"/>
      <gml:directedNode orientation="+" xlink:href="#684"/>
    </gml:Edge>
    <gml:Edge gml:id="1829">
      <gml:directedNode orientation="-" xlink:href="#684"/>
      <gml:directedNode orientation="+" xlink:href="#685"/>
    </gml:Edge>
    <gml:Edge gml:id="1830">
      <gml:directedNode orientation="-" xlink:href="#685"/>
      <gml:directedNode orientation="+" xlink:href="#680"/>
    </gml:Edge>
    <gml:Edge gml:id="1831">
      <gml:directedNode orientation="-" xlink:href="#686"/>
      <gml:directedNode orientation="+" xlink:href="#687"/>
    </gml:Edge>
    <gml:Edge gml:id="1832">
      <gml:directedNode orientation="-" xlink:href="#687"/>
      <gml:directedNode orientation="+" xlink:href="#682"/>
    </gml:Edge>
    <gml:Edge gml:id="1833">
      <gml:directedNode orientation="-" xlink:href="#681"/>
      <gml:directedNode orientation="+" xlink:href="#686"/>
    </gml:Edge>
    <gml:Edge gml:id="1834">
      <gml:directedNode orientation="-" xlink:href="#688"/>
      <gml:directedNode orientation="+" xlink:href="#689"/>
    </gml:Edge>
    <gml:Edge gml:id="1835">
      <gml:directedNode orientation="-" xlink:href="#689"/>
      <gml:directedNode orientation="+" xlink:href="#690"/>
    </gml:Edge>
    <gml:Edge gml:id="1836">
      <gml:directedNode orientation="-" xlink:href="#690"/>
      <gml:directedNode orientation="+" xlink:href="#691"/>
    </gml:Edge>
    <gml:Edge gml:id="1837">
      <gml:directedNode orientation="-" xlink:href="#691"/>
      <gml:directedNode orientation="+" xlink:href="#692"/>
    </gml:Edge>
    <gml:Edge gml:id="1838">
      <gml:directedNode orientation="-" xlink:href="#692"/>
      <gml:directedNode orientation="+" xlink:href="#693"/>
    </gml:Edge>
    <gml:Edge gml:id="1839">
      <gml:directedNode orientation="-" xlink:href="#693"/>
      <gml:directedNode orientation="+" xlink:href="#688"/>
    </gml:Edge>
    <gml:Edge gml:id="1840">
      <gml:directedNode orientation="-" xlink:href="#691"/>
      <gml:directedNode orientation="+" xlink:href="#694"/>
    </gml:Edge>
    <gml:Edge gml:id="1841">
      <gml:directedNode orientation="-" xlink:href="#694"/>
      <gml:directedNode orientation="+" xlink:href="#695"/>
    </gml:Edge>
    <gml:Edge gml:id="1842">
      <gml:directedNode orientation="-" xlink:href="#695"/>
      <gml:directedNode orientation="+" xlink:href="#692"/>
    </gml:Edge>
    <gml:Edge gml:id="1843">
      <gml:directedNode orientation="-" xlink:href="#696"/>
      <gml:directedNode orientation="+" xlink:href="#697"/>
    </gml:Edge>
    <gml:Edge gml:id="1844">
      <gml:directedNode orientation="-" xlink:href="#697"/>
      <gml:directedNode orientation="+" xlink:href="#698"/>
    </gml:Edge>
    <gml:Edge gml:id="1845">
      <gml:directedNode orientation="-" xlink:href="#698"/>
      <gml:directedNode orientation="+" xlink:href="#699"/>
    </gml:Edge>
    <gml:Edge gml:id="1846">
      <gml:directedNode orientation="-" xlink:href="#699"/>
      <gml:directedNode orientation="+" xlink:href="#700"/>
    </gml:Edge>
    <gml:Edge gml:id="1847">
      <gml:directedNode orientation="-" xlink:href="#700"/>
      <gml:directedNode orientation="+" xlink:href="#701"/>
    </gml:Edge>
    <gml:Edge gml:id="1848">
      <gml:directedNode orientation="-" xlink:href="#701"/>
      <gml:directedNode orientation="+" xlink:href="#696"/>
    </gml:Edge>
    <gml:Edge gml:id="1849">
      <gml:directedNode orientation="-" xlink:href="#702"/>
      <gml:directedNode orientation="+" xlink:href="#703"/>
    </gml:Edge>
    <gml:Edge gml:id="1850">
      <gml:directedNode orientation="-" xlink:href="#703"/>
      <gml:directedNode orientation="+" xlink:href="#698"/>
    </gml:Edge>
    <gml:Edge gml:id="1851">
      <gml:directedNode orientation="-" xlink:href="#697"/>
      <gml:directedNode orientation="+" xlink:href="#702"/>
    </gml:Edge>
    <gml:Edge gml:id="1852">
      <gml:directedNode orientation="-" xlink:href="#704"/>
      <gml:directedNode orientation="+" xlink:href="#705"/>
    </gml:Edge>
    <gml:Edge gml:id="1853">
      <gml:directedNode orientation="-" xlink:href="#705"/>
      <gml:directedNode orientation="+" xlink:href="#706"/>
    </gml:Edge>
    <gml:Edge gml:id="1854">
      <gml:directedNode orientation="-" xlink:href="#706"/>
      <gml:directedNode orientation="+" xlink:href="#707"/>
    </gml:Edge>
    <gml:Edge gml:id="1855">
      <gml:directedNode orientation="-" xlink:href="#707"/>
      <gml:directedNode orientation="+" xlink:href="#708"/>
    </gml:Edge>
    <gml:Edge gml:id="1856">
      <gml:directedNode orientation="-" xlink:href="#708"/>
      <gml:directedNode orientation="+" xlink:href="#709"/>
    </gml:Edge>
    <gml:Edge gml:id="1857">
      <gml:directedNode orientation="-" xlink:href="#709"/>
      <gml:directedNode orientation="+" xlink:href="#704"/>
    </gml:Edge>
    <gml:Edge gml:id="1858">
      <gml:directedNode orientation="-" xlink:href="#710"/>
      <gml:directedNode orientation="+" xlink:href="#711"/>
    </gml:Edge>
    <gml:Edge gml:id="1859">
      <gml:directedNode orientation="-" xlink:href="#711"/>
      <gml:directedNode orientation="+" xlink:href="#706"/>
    </gml:Edge>
    <gml:Edge gml:id="1860">
      <gml:directedNode orientation="-" xlink:href="#705"/>
      <gml:directedNode orientation="+" xlink:href="#710"/>
    </gml:Edge>
    <gml:Edge gml:id="1861">
      <gml:directedNode orientation="-" xlink:href="#712"/>
      <gml:directedNode orientation="+" xlink:href="#713"/>
    </gml:Edge>
    <gml:Edge gml:id="1862">
      <gml:directedNode orientation="-" xlink:href="#713"/>
      <gml:directedNode orientation="+" xlink:href="#714"/>
    </gml:Edge>
    <gml:Edge gml:id="1863">
      <gml:directedNode orientation="-" xlink:href="#714"/>
      <gml:directedNode orientation="+" xlink:href="#715"/>
    </gml:Edge>
    <gml:Edge gml:id="1864">
      <gml:directedNode orientation="-" xlink:href="#715"/>
      <gml:directedNode orientation="+" xlink:href="#716"/>
    </gml:Edge>
    <gml:Edge gml:id="1865">
      <gml:directedNode orientation="-" xlink:href="#716"/>
      <gml:directedNode orientation="+" xlink:href="#717"/>
    </gml:Edge>
    <gml:Edge gml:id="1866">
      <gml:directedNode orientation="-" xlink:href="#717"/>
      <gml:directedNode orientation="+" xlink:href="#712"/>
    </gml:Edge>
    <gml:Edge gml:id="1867">
      <gml:directedNode orientation="-" xlink:href="#715"/>
      <gml:directedNode orientation="+" xlink:href="#718"/>
    </gml:Edge>
    <gml:Edge gml:id="1868">
      <gml:directedNode orientation="-" xlink:href="#718"/>
      <gml:directedNode orientation="+" xlink:href="#719"/>
    </gml:Edge>
    <gml:Edge gml:id="1869">
      <gml:directedNode orientation="-" xlink:href="#719"/>
      <gml:directedNode orientation="+" xlink:href="#716"/>
    </gml:Edge>
    <gml:Edge gml:id="1870">
      <gml:directedNode orientation="-" xlink:href="#720"/>
      <gml:directedNode orientation="+" xlink:href="#721"/>
    </gml:Edge>
    <gml:Edge gml:id="1871">
      <gml:directedNode orientation="-" xlink:href="#721"/>
      <gml:directedNode orientation="+" xlink:href="#722"/>
    </gml:Edge>
    <gml:Edge gml:id="1872">
      <gml:directedNode orientation="-" xlink:href="#722"/>
      <gml:directedNode orientation="+" xlink:href="#723"/>
    </gml:Edge>
    <gml:Edge gml:id="1873">
      <gml:directedNode orientation="-" xlink:href="#723"/>
      <gml:directedNode orientation="+" xlink:href="#724"/>
    </gml:Edge>
    <gml:Edge gml:id="1874">
      <gml:directedNode orientation="-" xlink:href="#724"/>
      <gml:directedNode orientation="+" xlink:href="#725"/>
    </gml:Edge>
    <gml:Edge gml:id="1875">
      <gml:directedNode orientation="-" xlink:href="#725"/>
      <gml:directedNode orientation="+" xlink:href="#720"/>
    </gml:Edge>
    <gml:Edge gml:id="1876">
      <gml:directedNode orientation="-" xlink:href="#726"/>
      <gml:directedNode orientation="+" xlink:href="#727"/>
    </gml:Edge>
    <gml:Edge gml:id="1877">
      <gml:directedNode orientation="-" xlink:href="#727"/>
      <gml:directedNode orientation="+" xlink:href="#722"/>
    </gml:Edge>
    <gml:Edge gml:id="1878">
      <gml:directedNode orientation="-" xlink:href="#721"/>
      <gml:directedNode orientation="+" xlink:href="#726"/>
    </gml:Edge>
    <gml:Edge gml:id="1879">
      <gml:directedNode orientation="-" xlink:href="#728"/>
      <gml:directedNode orientation="+" xlink:href="#729"/>
    </gml:Edge>
    <gml:Edge gml:id="1880">
      <gml:directedNode orientation="-" xlink:href="#729"/>
      <gml:directedNode orientation="+" xlink:href="#730"/>
    </gml:Edge>
    <gml:Edge gml:id="1881">
      <gml:directedNode orientation="-" xlink:href="#730"/>
      <gml:directedNode orientation="+" xlink:href="#731"/>
    </gml:Edge>
    <gml:Edge gml:id="1882">
      <gml:directedNode orientation="-" xlink:href="#731"/>
      <gml:directedNode orientation="+" xlink:href="#732"/>
    </gml:Edge>
    <gml:Edge gml:id="1883">
      <gml:directedNode orientation="-" xlink:href="#732"/>
      <gml:directedNode orientation="+" xlink:href="#733"/>
    </gml:Edge>
    <gml:Edge gml:id="1884">
      <gml:directedNode orientation="-" xlink:href="#733"/>
      <gml:directedNode orientation="+" xlink:href="#728"/>
    </gml:Edge>
    <gml:Edge gml:id="1885">
      <gml:directedNode orientation="-" xlink:href="#734"/>
      <gml:directedNode orientation="+" xlink:href="#735"/>
    </gml:Edge>
    <gml:Edge gml:id="1886">
      <gml:directedNode orientation="-" xlink:href="#735"/>
      <gml:directedNode orientation="+" xlink:href="#730"/>
    </gml:Edge>
    <gml:Edge gml:id="1887">
      <gml:directedNode orientation="-" xlink:href="#729"/>
      <gml:directedNode orientation="+" xlink:href="#734"/>
    </gml:Edge>
    <gml:Edge gml:id="1888">
      <gml:directedNode orientation="-" xlink:href="#736"/>
      <gml:directedNode orientation="+" xlink:href="#737"/>
    </gml:Edge>
    <gml:Edge gml:id="1889">
      <gml:directedNode orientation="-" xlink:href="#737"/>
      <gml:directedNode orientation="+" xlink:href="#738"/>
    </gml:Edge>
    <gml:Edge gml:id="1890">
      <gml:directedNode orientation="-" xlink:href="#738"/>
      <gml:directedNode orientation="+" xlink:href="#739"/>
    </gml:Edge>
    <gml:Edge gml:id="1891">
      <gml:directedNode orientation="-" xlink:href="#739"/>
      <gml:directedNode orientation="+" xlink:href="#740"/>
    </gml:Edge>
    <gml:Edge gml:id="1892">
      <gml:directedNode orientation="-" xlink:href="#740"/>
      <gml:directedNode orientation="+" xlink:href="#741"/>
    </gml:Edge>
    <gml:Edge gml:id="1893">
      <gml:directedNode orientation="-" xlink:href="#741"/>
      <gml:directedNode orientation="+" xlink:href="#736"/>
    </gml:Edge>
    <gml:Edge gml:id="1894">
      <gml:directedNode orientation="-" xlink:href="#739"/>
      <gml:directedNode orientation="+" xlink:href="#742"/>
    </gml:Edge>
    <gml:Edge gml:id="1895">
      <gml:directedNode orientation="-" xlink:href="#742"/>
      <gml:directedNode orientation="+" xlink:href="#743"/>
    </gml:Edge>
    <gml:Edge gml:id="1896">
      <gml:directedNode orientation="-" xlink:href="#743"/>
      <gml:directedNode orientation="+" xlink:href="#740"/>
    </gml:Edge>
    <gml:Edge gml:id="1897">
      <gml:directedNode orientation="-" xlink:href="#744"/>
      <gml:directedNode orientation="+" xlink:href="#745"/>
    </gml:Edge>
    <gml:Edge gml:id="1898">
      <gml:directedNode orientation="-" xlink:href="#745"/>
      <gml:directedNode orientation="+" xlink:href="#746"/>
    </gml:Edge>
    <gml:Edge gml:id="1899">
      <gml:directedNode orientation="-" xlink:href="#746"/>
      <gml:directedNode orientation="+" xlink:href="#747"/>
    </gml:Edge>
    <gml:Edge gml:id="1900">
      <gml:directedNode orientation="-" xlink:href="#747"/>
      <gml:directedNode orientation="+" xlink:href="#748"/>
    </gml:Edge>
    <gml:Edge gml:id="1901">
      <gml:directedNode orientation="-" xlink:href="#748"/>
      <gml:directedNode orientation="+" xlink:href="#749"/>
    </gml:Edge>
    <gml:Edge gml:id="1902">
      <gml:directedNode orientation="-" xlink:href="#749"/>
      <gml:directedNode orientation="+" xlink:href="#744"/>
    </gml:Edge>
    <gml:Edge gml:id="1903">
      <gml:directedNode orientation="-" xlink:href="#750"/>
      <gml:directedNode orientation="+" xlink:href="#751"/>
    </gml:Edge>
    <gml:Edge gml:id="1904">
      <gml:directedNode orientation="-" xlink:href="#751"/>
      <gml:directedNode orientation="+" xlink:href="#746"/>
    </gml:Edge>
    <gml:Edge gml:id="1905">
      <gml:directedNode orientation="-" xlink:href="#745"/>
      <gml:directedNode orientation="+" xlink:href="#750"/>
    </gml:Edge>
    <gml:Edge gml:id="1906">
      <gml:directedNode orientation="-" xlink:href="#752"/>
      <gml:directedNode orientation="+" xlink:href="#753"/>
    </gml:Edge>
    <gml:Edge gml:id="1907">
      <gml:directedNode orientation="-" xlink:href="#753"/>
      <gml:directedNode orientation="+" xlink:href="#754"/>
    </gml:Edge>
    <gml:Edge gml:id="1908">
      <gml:directedNode orientation="-" xlink:href="#754"/>
      <gml:directedNode orientation="+" xlink:href="#755"/>
    </gml:Edge>
    <gml:Edge gml:id="1909">
      <gml:directedNode orientation="-" xlink:href="#755"/>
      <gml:directedNode orientation="+" xlink:href="#756"/>
    </gml:Edge>
    <gml:Edge gml:id="1910">
      <gml:directedNode orientation="-" xlink:href="#756"/>
      <gml:directedNode orientation="+" xlink:href="#757"/>
    </gml:Edge>
    <gml:Edge gml:id="1911">
      <gml:directedNode orientation="-" xlink:href="#757"/>
      <gml:directedNode orientation="+" xlink:href="#752"/>
    </gml:Edge>
    <gml:Edge gml:id="1912">
      <gml:directedNode orientation="-" xlink:href="#758"/>
      <gml:directedNode orientation="+" xlink:href="#759"/>
    </gml:Edge>
    <gml:Edge gml:id="1913">
      <gml:directedNode orientation="-" xlink:href="#759"/>
      <gml:directedNode orientation="+" xlink:href="#754"/>
    </gml:Edge>
    <gml:Edge gml:id="1914">
      <gml:directedNode orientation="-" xlink:href="#753"/>
      <gml:directedNode orientation="+" xlink:href="#758"/>
    </gml:Edge>
    <gml:Edge gml:id="1915">
      <gml:directedNode orientation="-" xlink:href="#760"/>
      <gml:directedNode orientation="+" xlink:href="#761"/>
    </gml:Edge>
    <gml:Edge gml:id="1916">
      <gml:directedNode orientation="-" xlink:href="#761"/>
      <gml:directedNode orientation="+" xlink:href="#762"/>
    </gml:Edge>
    <gml:Edge gml:id="1917">
      <gml:directedNode orientation="-" xlink:href="#762"/>
      <gml:directedNode orientation="+" xlink:href="#763"/>
    </gml:Edge>
    <gml:Edge gml:id="1918">
      <gml:directedNode orientation="-" xlink:href="#763"/>
      <gml:directedNode orientation="+" xlink:href="#764"/>
    </gml:Edge>
    <gml:Edge gml:id="1919">
      <gml:directedNode orientation="-" xlink:href="#764"/>
      <gml:directedNode orientation="+" xlink:href="#765"/>
    </gml:Edge>
    <gml:Edge gml:id="1920">
      <gml:directedNode orientation="-" xlink:href="#765"/>
      <gml:directedNode orientation="+" xlink:href="#760"/>
    </gml:Edge>
    <gml:Edge gml:id="1921">
      <gml:directedNode orientation="-" xlink:href="#763"/>
      <gml:directedNode orientation="+" xlink:href="#766"/>
    </gml:Edge>
    <gml:Edge gml:id="1922">
      <gml:directedNode orientation="-" xlink:href="#766"/>
      <gml:directedNode orientation="+" xlink:href="#767"/>
    </gml:Edge>
    <gml:Edge gml:id="1923">
      <gml:directedNode orientation="-" xlink:href="#767"/>
      <gml:directedNode orientation="+" xlink:href="#764"/>
    </gml:Edge>
    <gml:Edge gml:id="1924">
      <gml:directedNode orientation="-" xlink:href="#768"/>
      <gml:directedNode orientation="+" xlink:href="#769"/>
    </gml:Edge>
    <gml:Edge gml:id="1925">
      <gml:directedNode orientation="-" xlink:href="#769"/>
      <gml:directedNode orientation="+" xlink:href="#770"/>
    </gml:Edge>
    <gml:Edge gml:id="1926">
      <gml:directedNode orientation="-" xlink:href="#770"/>
      <gml:directedNode orientation="+" xlink:href="#771"/>
    </gml:Edge>
    <gml:Edge gml:id="1927">
      <gml:directedNode orientation="-" xlink:href="#771"/>
      <gml:directedNode orientation="+" xlink:href="#772"/>
    </gml:Edge>
    <gml:Edge gml:id="1928">
      <gml:directedNode orientation="-" xlink:href="#772"/>
      <gml:directedNode orientation="+" xlink:href="#773"/>
    </gml:Edge>
    <gml:Edge gml:id="1929">
      <gml:directedNode orientation="-" xlink:href="#773"/>
      <gml:directedNode orientation="+" xlink:href="#768"/>
    </gml:Edge>
    <gml:Edge gml:id="1930">
      <gml:directedNode orientation="-" xlink:href="#774"/>
      <gml:directedNode orientation="+" xlink:href="#775"/>
    </gml:Edge>
    <gml:Edge gml:id="1931">
      <gml:directedNode orientation="-" xlink:href="#775"/>
      <gml:directedNode orientation="+" xlink:href="#770"/>
    </gml:Edge>
    <gml:Edge gml:id="1932">
      <gml:directedNode orientation="-" xlink:href="#769"/>
      <gml:directedNode orientation="+" xlink:href="#774"/>
    </gml:Edge>
    <gml:Edge gml:id="1933">
      <gml:directedNode orientation="-" xlink:href="#776"/>
      <gml:directedNode orientation="+" xlink:href="#777"/>
    </gml:Edge>
    <gml:Edge gml:id="1934">
      <gml:directedNode orientation="-" xlink:href="#777"/>
      <gml:directedNode orientation="+" xlink:href="#778"/>
    </gml:Edge>
    <gml:Edge gml:id="1935">
      <gml:directedNode orientation="-" xlink:href="#778"/>
      <gml:directedNode orientation="+" xlink:href="#779"/>
    </gml:Edge>
    <gml:Edge gml:id="1936">
      <gml:directedNode orientation="-" xlink:href="#779"/>
      <gml:directedNode orientation="+" xlink:href="#780"/>
    </gml:Edge>
    <gml:Edge gml:id="1937">
      <gml:directedNode orientation="-" xlink:href="#780"/>
      <gml:directedNode orientation="+" xlink:href="#781"/>
    </gml:Edge>
    <gml:Edge gml:id="1938">
      <gml:directedNode orientation="-" xlink:href="#781"/>
      <gml:directedNode orientation="+" xlink:href="#776"/>
    </gml:Edge>
    <gml:Edge gml:id="1939">
      <gml:directedNode orientation="-" xlink:href="#782"/>
      <gml:directedNode orientation="+" xlink:href="#783"/>
    </gml:Edge>
    <gml:Edge gml:id="1940">
      <gml:directedNode orientation="-" xlink:href="#783"/>
      <gml:directedNode orientation="+" xlink:href="#778"/>
    </gml:Edge>
    <gml:Edge gml:id="1941">
      <gml:directedNode orientation="-" xlink:href="#777"/>
      <gml:directedNode orientation="+" xlink:href="#782"/>
    </gml:Edge>
    <gml:Edge gml:id="1942">
      <gml:directedNode orientation="-" xlink:href="#784"/>
      <gml:directedNode orientation="+" xlink:href="#785"/>
    </gml:Edge>
    <gml:Edge gml:id="1943">
      <gml:directedNode orientation="-" xlink:href="#785"/>
      <gml:directedNode orientation="+" xlink:href="#786"/>
    </gml:Edge>
    <gml:Edge gml:id="1944">
      <gml:directedNode orientation="-" xlink:href="#786"/>
      <gml:directedNode orientation="+" xlink:href="#787"/>
    </gml:Edge>
    <gml:Edge gml:id="1945">
      <gml:directedNode orientation="-" xlink:href="#787"/>
      <gml:directedNode orientation="+" xlink:href="#788"/>
    </gml:Edge>
    <gml:Edge gml:id="1946">
      <gml:directedNode orientation="-" xlink:href="#788"/>
      <gml:directedNode orientation="+" xlink:href="#789"/>
    </gml:Edge>
    <gml:Edge gml:id="1947">
      <gml:directedNode orientation="-" xlink:href="#789"/>
      <gml:directedNode orientation="+" xlink:href="#784"/>
    </gml:Edge>
    <gml:Edge gml:id="1948">
      <gml:directedNode orientation="-" xlink:href="#787"/>
      <gml:directedNode orientation="+" xlink:href="#790"/>
    </gml:Edge>
    <gml:Edge gml:id="1949">
      <gml:directedNode orientation="-" xlink:href="#790"/>
      <gml:directedNode orientation="+" xlink:href="#791"/>
    </gml:Edge>
    <gml:Edge gml:id="1950">
      <gml:directedNode orientation="-" xlink:href="#791"/>
      <gml:directedNode orientation="+" xlink:href="#788"/>
    </gml:Edge>
    <gml:Edge gml:id="1951">
      <gml:directedNode orientation="-" xlink:href="#792"/>
      <gml:directedNode orientation="+" xlink:href="#793"/>
    </gml:Edge>
    <gml:Edge gml:id="1952">
      <gml:directedNode orientation="-" xlink:href="#793"/>
      <gml:directedNode orientation="+" xlink:href="#794"/>
    </gml:Edge>
    <gml:Edge gml:id="1953">
      <gml:directedNode orientation="-" xlink:href="#794"/>
      <gml:directedNode orientation="+" xlink:href="#795"/>
    </gml:Edge>
    <gml:Edge gml:id="1954">
      <gml:directedNode orientation="-" xlink:href="#795"/>
      <gml:directedNode orientation="+" xlink:href="#796"/>
    </gml:Edge>
    <gml:Edge gml:id="1955">
      <gml:directedNode orientation="-" xlink:href="#796"/>
      <gml:directedNode orientation="+" xlink:href="#797"/>
    </gml:Edge>
    <gml:Edge gml:id="1956">
      <gml:directedNode orientation="-" xlink:href="#797"/>
      <gml:directedNode orientation="+" xlink:href="#792"/>
    </gml:Edge>
    <gml:Edge gml:id="1957">
      <gml:directedNode orientation="-" xlink:href="#798"/>
      <gml:directedNode orientation="+" xlink:href="#799"/>
    </gml:Edge>
    <gml:Edge gml:id="1958">
      <gml:directedNode orientation="-" xlink:href="#799"/>
      <gml:directedNode orientation="+" xlink:href="#794"/>
    </gml:Edge>
    <gml:Edge gml:id="1959">
      <gml:directedNode orientation="-" xlink:href="#793"/>
      <gml:directedNode orientation="+" xlink:href="#798"/>
    </gml:Edge>
    <gml:Edge gml:id="1960">
      <gml:directedNode orientation="-" xlink:href="#800"/>
      <gml:directedNode orientation="+" xlink:href="#801"/>
    </gml:Edge>
    <gml:Edge gml:id="1961">
      <gml:directedNode orientation="-" xlink:href="#801"/>
      <gml:directedNode orientation="+" xlink:href="#802"/>
    </gml:Edge>
    <gml:Edge gml:id="1962">
      <gml:directedNode orientation="-" xlink:href="#802"/>
      <gml:directedNode orientation="+" xlink:href="#803"/>
    </gml:Edge>
    <gml:Edge gml:id="1963">
      <gml:directedNode orientation="-" xlink:href="#803"/>
      <gml:directedNode orientation="+" xlink:href="#804"/>
    </gml:Edge>
    <gml:Edge gml:id="1964">
      <gml:directedNode orientation="-" xlink:href="#804"/>
      <gml:directedNode orientation="+" xlink:href="#805"/>
    </gml:Edge>
    <gml:Edge gml:id="1965">
      <gml:directedNode orientation="-" xlink:href="#805"/>
      <gml:directedNode orientation="+" xlink:href="#800"/>
    </gml:Edge>
    <gml:Edge gml:id="1966">
      <gml:directedNode orientation="-" xlink:href="#806"/>
      <gml:directedNode orientation="+" xlink:href="#807"/>
    </gml:Edge>
    <gml:Edge gml:id="1967">
      <gml:directedNode orientation="-" xlink:href="#807"/>
      <gml:directedNode orientation="+" xlink:href="#802"/>
    </gml:Edge>
    <gml:Edge gml:id="1968">
      <gml:directedNode orientation="-" xlink:href="#801"/>
      <gml:directedNode orientation="+" xlink:href="#806"/>
    </gml:Edge>
    <gml:Edge gml:id="1969">
      <gml:directedNode orientation="-" xlink:href="#808"/>
      <gml:directedNode orientation="+" xlink:href="#809"/>
    </gml:Edge>
    <gml:Edge gml:id="1970">
      <gml:directedNode orientation="-" xlink:href="#809"/>
      <gml:directedNode orientation="+" xlink:href="#810"/>
    </gml:Edge>
    <gml:Edge gml:id="1971">
      <gml:directedNode orientation="-" xlink:href="#810"/>
      <gml:directedNode orientation="+" xlink:href="#811"/>
    </gml:Edge>
    <gml:Edge gml:id="1972">
      <gml:directedNode orientation="-" xlink:href="#811"/>
      <gml:directedNode orientation="+" xlink:href="#812"/>
    </gml:Edge>
    <gml:Edge gml:id="1973">
      <gml:directedNode orientation="-" xlink:href="#812"/>
      <gml:directedNode orientation="+" xlink:href="#813"/>
    </gml:Edge>
    <gml:Edge gml:id="1974">
      <gml:directedNode orientation="-" xlink:href="#813"/>
      <gml:directedNode orientation="+" xlink:href="#808"/>
    </gml:Edge>
    <gml:Edge gml:id="1975">
      <gml:directedNode orientation="-" xlink:href="#811"/>
      <gml:directedNode orientation="+" xlink:href="#814"/>
    </gml:Edge>
    <gml:Edge gml:id="1976">
      <gml:directedNode orientation="-" xlink:href="#814"/>
      <gml:directedNode orientation="+" xlink:href="#815"/>
    </gml:Edge>
    <gml:Edge gml:id="1977">
      <gml:directedNode orientation="-" xlink:href="#815"/>
      <gml:directedNode orientation="+" xlink:href="#812"/>
    </gml:Edge>
    <gml:Edge gml:id="1978">
      <gml:directedNode orientation="-" xlink:href="#816"/>
      <gml:directedNode orientation="+" xlink:href="#817"/>
    </gml:Edge>
    <gml:Edge gml:id="1979">
      <gml:directedNode orientation="-" xlink:href="#817"/>
      <gml:directedNode orientation="+" xlink:href="#818"/>
    </gml:Edge>
    <gml:Edge gml:id="1980">
      <gml:directedNode orientation="-" xlink:href="#818"/>
      <gml:directedNode orientation="+" xlink:href="#819"/>
    </gml:Edge>
    <gml:Edge gml:id="1981">
      <gml:directedNode orientation="-" xlink:href="#819"/>
      <gml:directedNode orientation="+" xlink:href="#820"/>
    </gml:Edge>
    <gml:Edge gml:id="1982">
      <gml:directedNode orientation="-" xlink:href="#820"/>
      <gml:directedNode orientation="+" xlink:href="#821"/>
    </gml:Edge>
    <gml:Edge gml:id="1983">
      <gml:directedNode orientation="-" xlink:href="#821"/>
      <gml:directedNode orientation="+" xlink:href="#816"/>
    </gml:Edge>
    <gml:Edge gml:id="1984">
      <gml:directedNode orientation="-" xlink:href="#822"/>
      <gml:directedNode orientation="+" xlink:href="#823"/>
    </gml:Edge>
    <gml:Edge gml:id="1985">
      <gml:directedNode orientation="-" xlink:href="#823"/>
      <gml:directedNode orientation="+" xlink:href="#818"/>
    </gml:Edge>
    <gml:Edge gml:id="1986">
      <gml:directedNode orientation="-" xlink:href="#817"/>
      <gml:directedNode orientation="+" xlink:href="#822"/>
    </gml:Edge>
    <gml:Edge gml:id="1987">
      <gml:directedNode orientation="-" xlink:href="#824"/>
      <gml:directedNode orientation="+" xlink:href="#825"/>
    </gml:Edge>
    <gml:Edge gml:id="1988">
      <gml:directedNode orientation="-" xlink:href="#825"/>
      <gml:directedNode orientation="+" xlink:href="#826"/>
    </gml:Edge>
    <gml:Edge gml:id="1989">
      <gml:directedNode orientation="-" xlink:href="#826"/>
      <gml:directedNode orientation="+" xlink:href="#827"/>
    </gml:Edge>
    <gml:Edge gml:id="1990">
      <gml:directedNode orientation="-" xlink:href="#827"/>
      <gml:directedNode orientation="+" xlink:href="#828"/>
    </gml:Edge>
    <gml:Edge gml:id="1991">
      <gml:directedNode orientation="-" xlink:href="#828"/>
      <gml:directedNode orientation="+" xlink:href="#829"/>
    </gml:Edge>
    <gml:Edge gml:id="1992">
      <gml:directedNode orientation="-" xlink:href="#829"/>
      <gml:directedNode orientation="+" xlink:href="#824"/>
    </gml:Edge>
    <gml:Edge gml:id="1993">
      <gml:directedNode orientation="-" xlink:href="#830"/>
      <gml:directedNode orientation="+" xlink:href="#831"/>
    </gml:Edge>
    <gml:Edge gml:id="1994">
      <gml:directedNode orientation="-" xlink:href="#831"/>
      <gml:directedNode orientation="+" xlink:href="#826"/>
    </gml:Edge>
    <gml:Edge gml:id="1995">
      <gml:directedNode orientation="-" xlink:href="#825"/>
      <gml:directedNode orientation="+" xlink:href="#830"/>
    </gml:Edge>
    <gml:Edge gml:id="1996">
      <gml:directedNode orientation="-" xlink:href="#832"/>
      <gml:directedNode orientation="+" xlink:href="#833"/>
    </gml:Edge>
    <gml:Edge gml:id="1997">
      <gml:directedNode orientation="-" xlink:href="#833"/>
      <gml:directedNode orientation="+" xlink:href="#834"/>
    </gml:Edge>
    <gml:Edge gml:id="1998">
      <gml:directedNode orientation="-" xlink:href="#834"/>
      <gml:directedNode orientation="+" xlink:href="#835"/>
    </gml:Edge>
    <gml:Edge gml:id="1999">
      <gml:directedNode orientation="-" xlink:href="#835"/>
      <gml:directedNode orientation="+" xlink:href="#836"/>
    </gml:Edge>
    <gml:Edge gml:id="2000">
      <gml:directedNode orientation="-" xlink:href="#836"/>
      <gml:directedNode orientation="+" xlink:href="#837"/>
    </gml:Edge>
    <gml:Edge gml:id="2001">
      <gml:directedNode orientation="-" xlink:href="#837"/>
      <gml:directedNode orientation="+" xlink:href="#832"/>
    </gml:Edge>
    <gml:Edge gml:id="2002">
      <gml:directedNode orientation="-" xlink:href="#835"/>
      <gml:directedNode orientation="+" xlink:href="#838"/>
    </gml:Edge>
    <gml:Edge gml:id="2003">
      <gml:directedNode orientation="-" xlink:href="#838"/>
      <gml:directedNode orientation="+" xlink:href="#839"/>
    </gml:Edge>
    <gml:Edge gml:id="2004">
      <gml:directedNode orientation="-" xlink:href="#839"/>
      <gml:directedNode orientation="+" xlink:href="#836"/>
    </gml:Edge>
    <gml:Edge gml:id="2005">
      <gml:directedNode orientation="-" xlink:href="#840"/>
      <gml:directedNode orientation="+" xlink:href="#841"/>
    </gml:Edge>
    <gml:Edge gml:id="2006">
      <gml:directedNode orientation="-" xlink:href="#841"/>
      <gml:directedNode orientation="+" xlink:href="#842"/>
    </gml:Edge>
    <gml:Edge gml:id="2007">
      <gml:directedNode orientation="-" xlink:href="#842"/>
      <gml:directedNode orientation="+" xlink:href="#843"/>
    </gml:Edge>
    <gml:Edge gml:id="2008">
      <gml:directedNode orientation="-" xlink:href="#843"/>
      <gml:directedNode orientation="+" xlink:href="#844"/>
    </gml:Edge>
    <gml:Edge gml:id="2009">
      <gml:directedNode orientation="-" xlink:href="#844"/>
      <gml:directedNode orientation="+" xlink:href="#845"/>
    </gml:Edge>
    <gml:Edge gml:id="2010">
      <gml:directedNode orientation="-" xlink:href="#845"/>
      <gml:directedNode orientation="+" xlink:href="#840"/>
    </gml:Edge>
    <gml:Edge gml:id="2011">
      <gml:directedNode orientation="-" xlink:href="#846"/>
      <gml:directedNode orientation="+" xlink:href="#847"/>
    </gml:Edge>
    <gml:Edge gml:id="2012">
      <gml:directedNode orientation="-" xlink:href="#847"/>
      <gml:directedNode orientation="+" xlink:href="#842"/>
    </gml:Edge>
    <gml:Edge gml:id="2013">
      <gml:directedNode orientation="-" xlink:href="#841"/>
      <gml:directedNode orientation="+" xlink:href="#846"/>
    </gml:Edge>
    <gml:Edge gml:id="2014">
      <gml:directedNode orientation="-" xlink:href="#848"/>
      <gml:directedNode orientation="+" xlink:href="#849"/>
    </gml:Edge>
    <gml:Edge gml:id="2015">
      <gml:directedNode orientation="-" xlink:href="#849"/>
      <gml:directedNode orientation="+" xlink:href="#850"/>
    </gml:Edge>
    <gml:Edge gml:id="2016">
      <gml:directedNode orientation="-" xlink:href="#850"/>
      <gml:directedNode orientation="+" xlink:href="#851"/>
    </gml:Edge>
    <gml:Edge gml:id="2017">
      <gml:directedNode orientation="-" xlink:href="#851"/>
      <gml:directedNode orientation="+" xlink:href="#852"/>
    </gml:Edge>
    <gml:Edge gml:id="2018">
      <gml:directedNode orientation="-" xlink:href="#852"/>
      <gml:directedNode orientation="+" xlink:href="#853"/>
    </gml:Edge>
    <gml:Edge gml:id="2019">
      <gml:directedNode orientation="-" xlink:href="#853"/>
      <gml:directedNode orientation="+" xlink:href="#848"/>
    </gml:Edge>
    <gml:Edge gml:id="2020">
      <gml:directedNode orientation="-" xlink:href="#854"/>
      <gml:directedNode orientation="+" xlink:href="#855"/>
    </gml:Edge>
    <gml:Edge gml:id="2021">
      <gml:directedNode orientation="-" xlink:href="#855"/>
      <gml:directedNode orientation="+" xlink:href="#850"/>
    </gml:Edge>
    <gml:Edge gml:id="2022">
      <gml:directedNode orientation="-" xlink:href="#849"/>
      <gml:directedNode orientation="+" xlink:href="#854"/>
    </gml:Edge>
    <gml:Edge gml:id="2023">
      <gml:directedNode orientation="-" xlink:href="#856"/>
      <gml:directedNode orientation="+" xlink:href="#857"/>
    </gml:Edge>
    <gml:Edge gml:id="2024">
      <gml:directedNode orientation="-" xlink:href="#857"/>
      <gml:directedNode orientation="+" xlink:href="#858"/>
    </gml:Edge>
    <gml:Edge gml:id="2025">
      <gml:directedNode orientation="-" xlink:href="#858"/>
      <gml:directedNode orientation="+" xlink:href="#859"/>
    </gml:Edge>
    <gml:Edge gml:id="2026">
      <gml:directedNode orientation="-" xlink:href="#859"/>
      <gml:directedNode orientation="+" xlink:href="#860"/>
    </gml:Edge>
    <gml:Edge gml:id="2027">
      <gml:directedNode orientation="-" xlink:href="#860"/>
      <gml:directedNode orientation="+" xlink:href="#861"/>
    </gml:Edge>
    <gml:Edge gml:id="2028">
      <gml:directedNode orientation="-" xlink:href="#861"/>
      <gml:directedNode orientation="+" xlink:href="#856"/>
    </gml:Edge>
    <gml:Edge gml:id="2029">
      <gml:directedNode orientation="-" xlink:href="#859"/>
      <gml:directedNode orientation="+" xlink:href="#862"/>
    </gml:Edge>
    <gml:Edge gml:id="2030">
      <gml:directedNode orientation="-" xlink:href="#862"/>
      <gml:directedNode orientation="+" xlink:href="#863"/>
    </gml:Edge>
    <gml:Edge gml:id="2031">
      <gml:directedNode orientation="-" xlink:href="#863"/>
      <gml:directedNode orientation="+" xlink:href="#860"/>
    </gml:Edge>
    <gml:Edge gml:id="2032">
      <gml:directedNode orientation="-" xlink:href="#864"/>
      <gml:directedNode orientation="+" xlink:href="#865"/>
    </gml:Edge>
    <gml:Edge gml:id="2033">
      <gml:directedNode orientation="-" xlink:href="#865"/>
      <gml:directedNode orientation="+" xlink:href="#866"/>
    </gml:Edge>
    <gml:Edge gml:id="2034">
      <gml:directedNode orientation="-" xlink:href="#866"/>
      <gml:directedNode orientation="+" xlink:href="#867"/>
    </gml:Edge>
    <gml:Edge gml:id="2035">
      <gml:directedNode orientation="-" xlink:href="#867"/>
      <gml:directedNode orientation="+" xlink:href="#864"/>
    </gml:Edge>
    <gml:Edge gml:id="2036">
      <gml:directedNode orientation="-" xlink:href="#868"/>
      <gml:directedNode orientation="+" xlink:href="#869"/>
    </gml:Edge>
    <gml:Edge gml:id="2037">
      <gml:directedNode orientation="-" xlink:href="#869"/>
      <gml:directedNode orientation="+" xlink:href="#870"/>
    </gml:Edge>
    <gml:Edge gml:id="2038">
      <gml:directedNode orientation="-" xlink:href="#870"/>
      <gml:directedNode orientation="+" xlink:href="#871"/>
    </gml:Edge>
    <gml:Edge gml:id="2039">
      <gml:directedNode orientation="-" xlink:href="#871"/>
      <gml:directedNode orientation="+" xlink:href="#868"/>
    </gml:Edge>
    <gml:Edge gml:id="2040">
      <gml:directedNode orientation="-" xlink:href="#872"/>
      <gml:directedNode orientation="+" xlink:href="#873"/>
    </gml:Edge>
    <gml:Edge gml:id="2041">
      <gml:directedNode orientation="-" xlink:href="#873"/>
      <gml:directedNode orientation="+" xlink:href="#874"/>
    </gml:Edge>
    <gml:Edge gml:id="2042">
      <gml:directedNode orientation="-" xlink:href="#874"/>
      <gml:directedNode orientation="+" xlink:href="#875"/>
    </gml:Edge>
    <gml:Edge gml:id="2043">
      <gml:directedNode orientation="-" xlink:href="#875"/>
      <gml:directedNode orientation="+" xlink:href="#872"/>
    </gml:Edge>
    <gml:Edge gml:id="2044">
      <gml:directedNode orientation="-" xlink:href="#876"/>
      <gml:directedNode orientation="+" xlink:href="#877"/>
    </gml:Edge>
    <gml:Edge gml:id="2045">
      <gml:directedNode orientation="-" xlink:href="#877"/>
      <gml:directedNode orientation="+" xlink:href="#878"/>
    </gml:Edge>
    <gml:Edge gml:id="2046">
      <gml:directedNode orientation="-" xlink:href="#878"/>
      <gml:directedNode orientation="+" xlink:href="#879"/>
    </gml:Edge>
    <gml:Edge gml:id="2047">
      <gml:directedNode orientation="-" xlink:href="#879"/>
      <gml:directedNode orientation="+" xlink:href="#876"/>
    </gml:Edge>
    <gml:Edge gml:id="2048">
      <gml:directedNode orientation="-" xlink:href="#880"/>
      <gml:directedNode orientation="+" xlink:href="#881"/>
    </gml:Edge>
    <gml:Edge gml:id="2049">
      <gml:directedNode orientation="-" xlink:href="#881"/>
      <gml:directedNode orientation="+" xlink:href="#882"/>
    </gml:Edge>
    <gml:Edge gml:id="2050">
      <gml:directedNode orientation="-" xlink:href="#882"/>
      <gml:directedNode orientation="+" xlink:href="#883"/>
    </gml:Edge>
    <gml:Edge gml:id="2051">
      <gml:directedNode orientation="-" xlink:href="#883"/>
      <gml:directedNode orientation="+" xlink:href="#880"/>
    </gml:Edge>
    <gml:Edge gml:id="2052">
      <gml:directedNode orientation="-" xlink:href="#884"/>
      <gml:directedNode orientation="+" xlink:href="#885"/>
    </gml:Edge>
    <gml:Edge gml:id="2053">
      <gml:directedNode orientation="-" xlink:href="#885"/>
      <gml:directedNode orientation="+" xlink:href="#886"/>
    </gml:Edge>
    <gml:Edge gml:id="2054">
      <gml:directedNode orientation="-" xlink:href="#886"/>
      <gml:directedNode orientation="+" xlink:href="#887"/>
    </gml:Edge>
    <gml:Edge gml:id="2055">
      <gml:directedNode orientation="-" xlink:href="#887"/>
      <gml:directedNode orientation="+" xlink:href="#884"/>
    </gml:Edge>
    <gml:Edge gml:id="2056">
      <gml:directedNode orientation="-" xlink:href="#888"/>
      <gml:directedNode orientation="+" xlink:href="#889"/>
    </gml:Edge>
    <gml:Edge gml:id="2057">
      <gml:directedNode orientation="-" xlink:href="#889"/>
      <gml:directedNode orientation="+" xlink:href="#890"/>
    </gml:Edge>
    <gml:Edge gml:id="2058">
      <gml:directedNode orientation="-" xlink:href="#890"/>
      <gml:directedNode orientation="+" xlink:href="#891"/>
    </gml:Edge>
    <gml:Edge gml:id="2059">
      <gml:directedNode orientation="-" xlink:href="#891"/>
      <gml:directedNode orientation="+" xlink:href="#888"/>
    </gml:Edge>
    <gml:Edge gml:id="2060">
      <gml:directedNode orientation="-" xlink:href="#892"/>
      <gml:directedNode orientation="+" xlink:href="#893"/>
    </gml:Edge>
    <gml:Edge gml:id="2061">
      <gml:directedNode orientation="-" xlink:href="#893"/>
      <gml:directedNode orientation="+" xlink:href="#894"/>
    </gml:Edge>
    <gml:Edge gml:id="2062">
      <gml:directedNode orientation="-" xlink:href="#894"/>
      <gml:directedNode orientation="+" xlink:href="#895"/>
    </gml:Edge>
    <gml:Edge gml:id="2063">
      <gml:directedNode orientation="-" xlink:href="#895"/>
      <gml:directedNode orientation="+" xlink:href="#892"/>
    </gml:Edge>
    <gml:Edge gml:id="2064">
      <gml:directedNode orientation="-" xlink:href="#896"/>
      <gml:directedNode orientation="+" xlink:href="#897"/>
    </gml:Edge>
    <gml:Edge gml:id="2065">
      <gml:directedNode orientation="-" xlink:href="#897"/>
      <gml:directedNode orientation="+" xlink:href="#898"/>
    </gml:Edge>
    <gml:Edge gml:id="2066">
      <gml:directedNode orientation="-" xlink:href="#898"/>
      <gml:directedNode orientation="+" xlink:href="#899"/>
    </gml:Edge>
    <gml:Edge gml:id="2067">
      <gml:directedNode orientation="-" xlink:href="#899"/>
      <gml:directedNode orientation="+" xlink:href="#896"/>
    </gml:Edge>
    <gml:Edge gml:id="2068">
      <gml:directedNode orientation="-" xlink:href="#900"/>
      <gml:directedNode orientation="+" xlink:href="#901"/>
    </gml:Edge>
    <gml:Edge gml:id="2069">
      <gml:directedNode orientation="-" xlink:href="#901"/>
      <gml:directedNode orientation="+" xlink:href="#902"/>
    </gml:Edge>
    <gml:Edge gml:id="2070">
      <gml:directedNode orientation="-" xlink:href="#902"/>
      <gml:directedNode orientation="+" xlink:href="#903"/>
    </gml:Edge>
    <gml:Edge gml:id="2071">
      <gml:directedNode orientation="-" xlink:href="#903"/>
      <gml:directedNode orientation="+" xlink:href="#900"/>
    </gml:Edge>
    <gml:Edge gml:id="2072">
      <gml:directedNode orientation="-" xlink:href="#904"/>
      <gml:directedNode orientation="+" xlink:href="#905"/>
    </gml:Edge>
    <gml:Edge gml:id="2073">
      <gml:directedNode orientation="-" xlink:href="#905"/>
      <gml:directedNode orientation="+" xlink:href="#906"/>
    </gml:Edge>
    <gml:Edge gml:id="2074">
      <gml:directedNode orientation="-" xlink:href="#906"/>
      <gml:directedNode orientation="+" xlink:href="#907"/>
    </gml:Edge>
    <gml:Edge gml:id="2075">
      <gml:directedNode orientation="-" xlink:href="#907"/>
      <gml:directedNode orientation="+" xlink:href="#904"/>
    </gml:Edge>
    <gml:Edge gml:id="2076">
      <gml:directedNode orientation="-" xlink:href="#908"/>
      <gml:directedNode orientation="+" xlink:href="#909"/>
    </gml:Edge>
    <gml:Edge gml:id="2077">
      <gml:directedNode orientation="-" xlink:href="#909"/>
      <gml:directedNode orientation="+" xlink:href="#910"/>
    </gml:Edge>
    <gml:Edge gml:id="2078">
      <gml:directedNode orientation="-" xlink:href="#910"/>
      <gml:directedNode orientation="+" xlink:href="#911"/>
    </gml:Edge>
    <gml:Edge gml:id="2079">
      <gml:directedNode orientation="-" xlink:href="#911"/>
      <gml:directedNode orientation="+" xlink:href="#908"/>
    </gml:Edge>
    <gml:Edge gml:id="2080">
      <gml:directedNode orientation="-" xlink:href="#912"/>
      <gml:directedNode orientation="+" xlink:href="#913"/>
    </gml:Edge>
    <gml:Edge gml:id="2081">
      <gml:directedNode orientation="-" xlink:href="#913"/>
      <gml:directedNode orientation="+" xlink:href="#914"/>
    </gml:Edge>
    <gml:Edge gml:id="2082">
      <gml:directedNode orientation="-" xlink:href="#914"/>
      <gml:directedNode orientation="+" xlink:href="#915"/>
    </gml:Edge>
    <gml:Edge gml:id="2083">
      <gml:directedNode orientation="-" xlink:href="#915"/>
      <gml:directedNode orientation="+" xlink:href="#912"/>
    </gml:Edge>
    <gml:Edge gml:id="2084">
      <gml:directedNode orientation="-" xlink:href="#916"/>
      <gml:directedNode orientation="+" xlink:href="#917"/>
    </gml:Edge>
    <gml:Edge gml:id="2085">
      <gml:directedNode orientation="-" xlink:href="#917"/>
      <gml:directedNode orientation="+" xlink:href="#918"/>
    </gml:Edge>
    <gml:Edge gml:id="2086">
      <gml:directedNode orientation="-" xlink:href="#918"/>
      <gml:directedNode orientation="+" xlink:href="#919"/>
    </gml:Edge>
    <gml:Edge gml:id="2087">
      <gml:directedNode orientation="-" xlink:href="#919"/>
      <gml:directedNode orientation="+" xlink:href="#916"/>
    </gml:Edge>
    <gml:Edge gml:id="2088">
      <gml:directedNode orientation="-" xlink:href="#920"/>
      <gml:directedNode orientation="+" xlink:href="#921"/>
    </gml:Edge>
    <gml:Edge gml:id="2089">
      <gml:directedNode orientation="-" xlink:href="#921"/>
      <gml:directedNode orientation="+" xlink:href="#922"/>
    </gml:Edge>
    <gml:Edge gml:id="2090">
      <gml:directedNode orientation="-" xlink:href="#922"/>
      <gml:directedNode orientation="+" xlink:href="#923"/>
    </gml:Edge>
    <gml:Edge gml:id="2091">
      <gml:directedNode orientation="-" xlink:href="#923"/>
      <gml:directedNode orientation="+" xlink:href="#920"/>
    </gml:Edge>
    <gml:Edge gml:id="2092">
      <gml:directedNode orientation="-" xlink:href="#924"/>
      <gml:directedNode orientation="+" xlink:href="#925"/>
    </gml:Edge>
    <gml:Edge gml:id="2093">
      <gml:directedNode orientation="-" xlink:href="#925"/>
      <gml:directedNode orientation="+" xlink:href="#926"/>
    </gml:Edge>
    <gml:Edge gml:id="2094">
      <gml:directedNode orientation="-" xlink:href="#926"/>
      <gml:directedNode orientation="+" xlink:href="#927"/>
    </gml:Edge>
    <gml:Edge gml:id="2095">
      <gml:directedNode orientation="-" xlink:href="#927"/>
      <gml:directedNode orientation="+" xlink:href="#924"/>
    </gml:Edge>
    <gml:Edge gml:id="2096">
      <gml:directedNode orientation="-" xlink:href="#928"/>
      <gml:directedNode orientation="+" xlink:href="#929"/>
    </gml:Edge>
    <gml:Edge gml:id="2097">
      <gml:directedNode orientation="-" xlink:href="#929"/>
      <gml:directedNode orientation="+" xlink:href="#930"/>
    </gml:Edge>
    <gml:Edge gml:id="2098">
      <gml:directedNode orientation="-" xlink:href="#930"/>
      <gml:directedNode orientation="+" xlink:href="#931"/>
    </gml:Edge>
    <gml:Edge gml:id="2099">
      <gml:directedNode orientation="-" xlink:href="#931"/>
      <gml:directedNode orientation="+" xlink:href="#928"/>
    </gml:Edge>
    <gml:Edge gml:id="2100">
      <gml:directedNode orientation="-" xlink:href="#932"/>
      <gml:directedNode orientation="+" xlink:href="#933"/>
    </gml:Edge>
    <gml:Edge gml:id="2101">
      <gml:directedNode orientation="-" xlink:href="#933"/>
      <gml:directedNode orientation="+" xlink:href="#934"/>
    </gml:Edge>
    <gml:Edge gml:id="2102">
      <gml:directedNode orientation="-" xlink:href="#934"/>
      <gml:directedNode orientation="+" xlink:href="#935"/>
    </gml:Edge>
    <gml:Edge gml:id="2103">
      <gml:directedNode orientation="-" xlink:href="#935"/>
      <gml:directedNode orientation="+" xlink:href="#932"/>
    </gml:Edge>
    <gml:Edge gml:id="2104">
      <gml:directedNode orientation="-" xlink:href="#936"/>
      <gml:directedNode orientation="+" xlink:href="#937"/>
    </gml:Edge>
    <gml:Edge gml:id="2105">
      <gml:directedNode orientation="-" xlink:href="#937"/>
      <gml:directedNode orientation="+" xlink:href="#938"/>
    </gml:Edge>
    <gml:Edge gml:id="2106">
      <gml:directedNode orientation="-" xlink:href="#938"/>
      <gml:directedNode orientation="+" xlink:href="#939"/>
    </gml:Edge>
    <gml:Edge gml:id="2107">
      <gml:directedNode orientation="-" xlink:href="#939"/>
      <gml:directedNode orientation="+" xlink:href="#936"/>
    </gml:Edge>
    <gml:Edge gml:id="2108">
      <gml:directedNode orientation="-" xlink:href="#940"/>
      <gml:directedNode orientation="+" xlink:href="#941"/>
    </gml:Edge>
    <gml:Edge gml:id="2109">
      <gml:directedNode orientation="-" xlink:href="#941"/>
      <gml:directedNode orientation="+" xlink:href="#942"/>
    </gml:Edge>
    <gml:Edge gml:id="2110">
      <gml:directedNode orientation="-" xlink:href="#942"/>
      <gml:directedNode orientation="+" xlink:href="#943"/>
    </gml:Edge>
    <gml:Edge gml:id="2111">
      <gml:directedNode orientation="-" xlink:href="#943"/>
      <gml:directedNode orientation="+" xlink:href="#940"/>
    </gml:Edge>
    <gml:Edge gml:id="2112">
      <gml:directedNode orientation="-" xlink:href="#944"/>
      <gml:directedNode orientation="+" xlink:href="#945"/>
    </gml:Edge>
    <gml:Edge gml:id="2113">
      <gml:directedNode orientation="-" xlink:href="#945"/>
      <gml:directedNode orientation="+" xlink:href="#946"/>
    </gml:Edge>
    <gml:Edge gml:id="2114">
      <gml:directedNode orientation="-" xlink:href="#946"/>
      <gml:directedNode orientation="+" xlink:href="#947"/>
    </gml:Edge>
    <gml:Edge gml:id="2115">
      <gml:directedNode orientation="-" xlink:href="#947"/>
      <gml:directedNode orientation="+" xlink:href="#944"/>
    </gml:Edge>
    <gml:Edge gml:id="2116">
      <gml:directedNode orientation="-" xlink:href="#948"/>
      <gml:directedNode orientation="+" xlink:href="#949"/>
    </gml:Edge>
    <gml:Edge gml:id="2117">
      <gml:directedNode orientation="-" xlink:href="#949"/>
      <gml:directedNode orientation="+" xlink:href="#950"/>
    </gml:Edge>
    <gml:Edge gml:id="2118">
      <gml:directedNode orientation="-" xlink:href="#950"/>
      <gml:directedNode orientation="+" xlink:href="#951"/>
    </gml:Edge>
    <gml:Edge gml:id="2119">
      <gml:directedNode orientation="-" xlink:href="#951"/>
      <gml:directedNode orientation="+" xlink:href="#948"/>
    </gml:Edge>
    <gml:Edge gml:id="2120">
      <gml:directedNode orientation="-" xlink:href="#952"/>
      <gml:directedNode orientation="+" xlink:href="#953"/>
    </gml:Edge>
    <gml:Edge gml:id="2121">
      <gml:directedNode orientation="-" xlink:href="#953"/>
      <gml:directedNode orientation="+" xlink:href="#954"/>
    </gml:Edge>
    <gml:Edge gml:id="2122">
      <gml:directedNode orientation="-" xlink:href="#954"/>
      <gml:directedNode orientation="+" xlink:href="#955"/>
    </gml:Edge>
    <gml:Edge gml:id="2123">
      <gml:directedNode orientation="-" xlink:href="#955"/>
      <gml:directedNode orientation="+" xlink:href="#952"/>
    </gml:Edge>
    <gml:Edge gml:id="2124">
      <gml:directedNode orientation="-" xlink:href="#956"/>
      <gml:directedNode orientation="+" xlink:href="#957"/>
    </gml:Edge>
    <gml:Edge gml:id="2125">
      <gml:directedNode orientation="-" xlink:href="#957"/>
      <gml:directedNode orientation="+" xlink:href="#958"/>
    </gml:Edge>
    <gml:Edge gml:id="2126">
      <gml:directedNode orientation="-" xlink:href="#958"/>
      <gml:directedNode orientation="+" xlink:href="#959"/>
    </gml:Edge>
    <gml:Edge gml:id="2127">
      <gml:directedNode orientation="-" xlink:href="#959"/>
      <gml:directedNode orientation="+" xlink:href="#956"/>
    </gml:Edge>
    <gml:Edge gml:id="2128">
      <gml:directedNode orientation="-" xlink:href="#960"/>
      <gml:directedNode orientation="+" xlink:href="#961"/>
    </gml:Edge>
    <gml:Edge gml:id="2129">
      <gml:directedNode orientation="-" xlink:href="#961"/>
      <gml:directedNode orientation="+" xlink:href="#962"/>
    </gml:Edge>
    <gml:Edge gml:id="2130">
      <gml:directedNode orientation="-" xlink:href="#962"/>
      <gml:directedNode orientation="+" xlink:href="#963"/>
    </gml:Edge>
    <gml:Edge gml:id="2131">
      <gml:directedNode orientation="-" xlink:href="#963"/>
      <gml:directedNode orientation="+" xlink:href="#960"/>
    </gml:Edge>
    <gml:Edge gml:id="2132">
      <gml:directedNode orientation="-" xlink:href="#964"/>
      <gml:directedNode orientation="+" xlink:href="#965"/>
    </gml:Edge>
    <gml:Edge gml:id="2133">
      <gml:directedNode orientation="-" xlink:href="#965"/>
      <gml:directedNode orientation="+" xlink:href="#966"/>
    </gml:Edge>
    <gml:Edge gml:id="2134">
      <gml:directedNode orientation="-" xlink:href="#966"/>
      <gml:directedNode orientation="+" xlink:href="#967"/>
    </gml:Edge>
    <gml:Edge gml:id="2135">
      <gml:directedNode orientation="-" xlink:href="#967"/>
      <gml:directedNode orientation="+" xlink:href="#964"/>
    </gml:Edge>
    <gml:Edge gml:id="2136">
      <gml:directedNode orientation="-" xlink:href="#968"/>
      <gml:directedNode orientation="+" xlink:href="#969"/>
    </gml:Edge>
    <gml:Edge gml:id="2137">
      <gml:directedNode orientation="-" xlink:href="#969"/>
      <gml:directedNode orientation="+" xlink:href="#970"/>
    </gml:Edge>
    <gml:Edge gml:id="2138">
      <gml:directedNode orientation="-" xlink:href="#970"/>
      <gml:directedNode orientation="+" xlink:href="#971"/>
    </gml:Edge>
    <gml:Edge gml:id="2139">
      <gml:directedNode orientation="-" xlink:href="#971"/>
      <gml:directedNode orientation="+" xlink:href="#968"/>
    </gml:Edge>
    <gml:Edge gml:id="2140">
      <gml:directedNode orientation="-" xlink:href="#972"/>
      <gml:directedNode orientation="+" xlink:href="#973"/>
    </gml:Edge>
    <gml:Edge gml:id="2141">
      <gml:directedNode orientation="-" xlink:href="#973"/>
      <gml:directedNode orientation="+" xlink:href="#974"/>
    </gml:Edge>
    <gml:Edge gml:id="2142">
      <gml:directedNode orientation="-" xlink:href="#974"/>
      <gml:directedNode orientation="+" xlink:href="#975"/>
    </gml:Edge>
    <gml:Edge gml:id="2143">
      <gml:directedNode orientation="-" xlink:href="#975"/>
      <gml:directedNode orientation="+" xlink:href="#972"/>
    </gml:Edge>
    <gml:Edge gml:id="2144">
      <gml:directedNode orientation="-" xlink:href="#976"/>
      <gml:directedNode orientation="+" xlink:href="#977"/>
    </gml:Edge>
    <gml:Edge gml:id="2145">
      <gml:directedNode orientation="-" xlink:href="#977"/>
      <gml:directedNode orientation="+" xlink:href="#978"/>
    </gml:Edge>
    <gml:Edge gml:id="2146">
      <gml:directedNode orientation="-" xlink:href="#978"/>
      <gml:directedNode orientation="+" xlink:href="#979"/>
    </gml:Edge>
    <gml:Edge gml:id="2147">
      <gml:directedNode orientation="-" xlink:href="#979"/>
      <gml:directedNode orientation="+" xlink:href="#976"/>
    </gml:Edge>
    <gml:Edge gml:id="2148">
      <gml:directedNode orientation="-" xlink:href="#980"/>
      <gml:directedNode orientation="+" xlink:href="#981"/>
    </gml:Edge>
    <gml:Edge gml:id="2149">
      <gml:directedNode orientation="-" xlink:href="#981"/>
      <gml:directedNode orientation="+" xlink:href="#982"/>
    </gml:Edge>
    <gml:Edge gml:id="2150">
      <gml:directedNode orientation="-" xlink:href="#982"/>
      <gml:directedNode orientation="+" xlink:href="#983"/>
    </gml:Edge>
    <gml:Edge gml:id="2151">
      <gml:directedNode orientation="-" xlink:href="#983"/>
      <gml:directedNode orientation="+" xlink:href="#980"/>
    </gml:Edge>
    <gml:Edge gml:id="2152">
      <gml:directedNode orientation="-" xlink:href="#984"/>
      <gml:directedNode orientation="+" xlink:href="#985"/>
    </gml:Edge>
    <gml:Edge gml:id="2153">
      <gml:directedNode orientation="-" xlink:href="#985"/>
      <gml:directedNode orientation="+" xlink:href="#986"/>
    </gml:Edge>
    <gml:Edge gml:id="2154">
      <gml:directedNode orientation="-" xlink:href="#986"/>
      <gml:directedNode orientation="+" xlink:href="#987"/>
    </gml:Edge>
    <gml:Edge gml:id="2155">
      <gml:directedNode orientation="-" xlink:href="#987"/>
      <gml:directedNode orientation="+" xlink:href="#984"/>
    </gml:Edge>
    <gml:Edge gml:id="2156">
      <gml:directedNode orientation="-" xlink:href="#988"/>
      <gml:directedNode orientation="+" xlink:href="#989"/>
    </gml:Edge>
    <gml:Edge gml:id="2157">
      <gml:directedNode orientation="-" xlink:href="#989"/>
      <gml:directedNode orientation="+" xlink:href="#990"/>
    </gml:Edge>
    <gml:Edge gml:id="2158">
      <gml:directedNode orientation="-" xlink:href="#990"/>
      <gml:directedNode orientation="+" xlink:href="#991"/>
    </gml:Edge>
    <gml:Edge gml:id="2159">
      <gml:directedNode orientation="-" xlink:href="#991"/>
      <gml:directedNode orientation="+" xlink:href="#988"/>
    </gml:Edge>
    <gml:Edge gml:id="2160">
      <gml:directedNode orientation="-" xlink:href="#992"/>
      <gml:directedNode orientation="+" xlink:href="#993"/>
    </gml:Edge>
    <gml:Edge gml:id="2161">
      <gml:directedNode orientation="-" xlink:href="#993"/>
      <gml:directedNode orientation="+" xlink:href="#994"/>
    </gml:Edge>
    <gml:Edge gml:id="2162">
      <gml:directedNode orientation="-" xlink:href="#994"/>
      <gml:directedNode orientation="+" xlink:href="#995"/>
    </gml:Edge>
    <gml:Edge gml:id="2163">
      <gml:directedNode orientation="-" xlink:href="#995"/>
      <gml:directedNode orientation="+" xlink:href="#992"/>
    </gml:Edge>
    <gml:Edge gml:id="2164">
      <gml:directedNode orientation="-" xlink:href="#996"/>
      <gml:directedNode orientation="+" xlink:href="#997"/>
    </gml:Edge>
    <gml:Edge gml:id="2165">
      <gml:directedNode orientation="-" xlink:href="#997"/>
      <gml:directedNode orientation="+" xlink:href="#998"/>
    </gml:Edge>
    <gml:Edge gml:id="2166">
      <gml:directedNode orientation="-" xlink:href="#998"/>
      <gml:directedNode orientation="+" xlink:href="#999"/>
    </gml:Edge>
    <gml:Edge gml:id="2167">
      <gml:directedNode orientation="-" xlink:href="#999"/>
      <gml:directedNode orientation="+" xlink:href="#996"/>
    </gml:Edge>
    <gml:Edge gml:id="2168">
      <gml:directedNode orientation="-" xlink:href="#1000"/>
      <gml:directedNode orientation="+" xlink:href="#1001"/>
    </gml:Edge>
    <gml:Edge gml:id="2169">
      <gml:directedNode orientation="-" xlink:href="#1001"/>
      <gml:directedNode orientation="+" xlink:href="#1002"/>
    </gml:Edge>
    <gml:Edge gml:id="2170">
      <gml:directedNode orientation="-" xlink:href="#1002"/>
      <gml:directedNode orientation="+" xlink:href="#1003"/>
    </gml:Edge>
    <gml:Edge gml:id="2171">
      <gml:directedNode orientation="-" xlink:href="#1003"/>
      <gml:directedNode orientation="+" xlink:href="#1000"/>
    </gml:Edge>
    <gml:Edge gml:id="2172">
      <gml:directedNode orientation="-" xlink:href="#1004"/>
      <gml:directedNode orientation="+" xlink:href="#1005"/>
    </gml:Edge>
    <gml:Edge gml:id="2173">
      <gml:directedNode orientation="-" xlink:href="#1005"/>
      <gml:directedNode orientation="+" xlink:href="#1006"/>
    </gml:Edge>
    <gml:Edge gml:id="2174">
      <gml:directedNode orientation="-" xlink:href="#1006"/>
      <gml:directedNode orientation="+" xlink:href="#1007"/>
    </gml:Edge>
    <gml:Edge gml:id="2175">
      <gml:directedNode orientation="-" xlink:href="#1007"/>
      <gml:directedNode orientation="+" xlink:href="#1004"/>
    </gml:Edge>
    <gml:Edge gml:id="2176">
      <gml:directedNode orientation="-" xlink:href="#1008"/>
      <gml:directedNode orientation="+" xlink:href="#1009"/>
    </gml:Edge>
    <gml:Edge gml:id="2177">
      <gml:directedNode orientation="-" xlink:href="#1009"/>
      <gml:directedNode orientation="+" xlink:href="#1010"/>
    </gml:Edge>
    <gml:Edge gml:id="2178">
      <gml:directedNode orientation="-" xlink:href="#1010"/>
      <gml:directedNode orientation="+" xlink:href="#1011"/>
    </gml:Edge>
    <gml:Edge gml:id="2179">
      <gml:directedNode orientation="-" xlink:href="#1011"/>
      <gml:directedNode orientation="+" xlink:href="#1008"/>
    </gml:Edge>
    <gml:Edge gml:id="2180">
      <gml:directedNode orientation="-" xlink:href="#1012"/>
      <gml:directedNode orientation="+" xlink:href="#1013"/>
    </gml:Edge>
    <gml:Edge gml:id="2181">
      <gml:directedNode orientation="-" xlink:href="#1013"/>
      <gml:directedNode orientation="+" xlink:href="#1014"/>
    </gml:Edge>
    <gml:Edge gml:id="2182">
      <gml:directedNode orientation="-" xlink:href="#1014"/>
      <gml:directedNode orientation="+" xlink:href="#1015"/>
    </gml:Edge>
    <gml:Edge gml:id="2183">
      <gml:directedNode orientation="-" xlink:href="#1015"/>
      <gml:directedNode orientation="+" xlink:href="#1012"/>
    </gml:Edge>
    <gml:Edge gml:id="2184">
      <gml:directedNode orientation="-" xlink:href="#1016"/>
      <gml:directedNode orientation="+" xlink:href="#1017"/>
    </gml:Edge>
    <gml:Edge gml:id="2185">
      <gml:directedNode orientation="-" xlink:href="#1017"/>
      <gml:directedNode orientation="+" xlink:href="#1018"/>
    </gml:Edge>
    <gml:Edge gml:id="2186">
      <gml:directedNode orientation="-" xlink:href="#1018"/>
      <gml:directedNode orientation="+" xlink:href="#1019"/>
    </gml:Edge>
    <gml:Edge gml:id="2187">
      <gml:directedNode orientation="-" xlink:href="#1019"/>
      <gml:directedNode orientation="+" xlink:href="#1016"/>
    </gml:Edge>
    <gml:Edge gml:id="2188">
      <gml:directedNode orientation="-" xlink:href="#1020"/>
      <gml:directedNode orientation="+" xlink:href="#1021"/>
    </gml:Edge>
    <gml:Edge gml:id="2189">
      <gml:directedNode orientation="-" xlink:href="#1021"/>
      <gml:directedNode orientation="+" xlink:href="#1022"/>
    </gml:Edge>
    <gml:Edge gml:id="2190">
      <gml:directedNode orientation="-" xlink:href="#1022"/>
      <gml:directedNode orientation="+" xlink:href="#1023"/>
    </gml:Edge>
    <gml:Edge gml:id="2191">
      <gml:directedNode orientation="-" xlink:href="#1023"/>
      <gml:directedNode orientation="+" xlink:href="#1020"/>
    </gml:Edge>
    <gml:Edge gml:id="2192">
      <gml:directedNode orientation="-" xlink:href="#1024"/>
      <gml:directedNode orientation="+" xlink:href="#1025"/>
    </gml:Edge>
    <gml:Edge gml:id="2193">
      <gml:directedNode orientation="-" xlink:href="#1025"/>
      <gml:directedNode orientation="+" xlink:href="#1026"/>
    </gml:Edge>
    <gml:Edge gml:id="2194">
      <gml:directedNode orientation="-" xlink:href="#1026"/>
      <gml:directedNode orientation="+" xlink:href="#1027"/>
    </gml:Edge>
    <gml:Edge gml:id="2195">
      <gml:directedNode orientation="-" xlink:href="#1027"/>
      <gml:directedNode orientation="+" xlink:href="#1024"/>
    </gml:Edge>
    <gml:Edge gml:id="2196">
      <gml:directedNode orientation="-" xlink:href="#1028"/>
      <gml:directedNode orientation="+" xlink:href="#1029"/>
    </gml:Edge>
    <gml:Edge gml:id="2197">
      <gml:directedNode orientation="-" xlink:href="#1029"/>
      <gml:directedNode orientation="+" xlink:href="#1030"/>
    </gml:Edge>
    <gml:Edge gml:id="2198">
      <gml:directedNode orientation="-" xlink:href="#1030"/>
      <gml:directedNode orientation="+" xlink:href="#1031"/>
    </gml:Edge>
    <gml:Edge gml:id="2199">
      <gml:directedNode orientation="-" xlink:href="#1031"/>
      <gml:directedNode orientation="+" xlink:href="#1028"/>
    </gml:Edge>
    <gml:Edge gml:id="2200">
      <gml:directedNode orientation="-" xlink:href="#1032"/>
      <gml:directedNode orientation="+" xlink:href="#1033"/>
    </gml:Edge>
    <gml:Edge gml:id="2201">
      <gml:directedNode orientation="-" xlink:href="#1033"/>
      <gml:directedNode orientation="+" xlink:href="#1034"/>
    </gml:Edge>
    <gml:Edge gml:id="2202">
      <gml:directedNode orientation="-" xlink:href="#1034"/>
      <gml:directedNode orientation="+" xlink:href="#1035"/>
    </gml:Edge>
    <gml:Edge gml:id="2203">
      <gml:directedNode orientation="-" xlink:href="#1035"/>
      <gml:directedNode orientation="+" xlink:href="#1032"/>
    </gml:Edge>
    <gml:Edge gml:id="2204">
      <gml:directedNode orientation="-" xlink:href="#1036"/>
      <gml:directedNode orientation="+" xlink:href="#1037"/>
    </gml:Edge>
    <gml:Edge gml:id="2205">
      <gml:directedNode orientation="-" xlink:href="#1037"/>
      <gml:directedNode orientation="+" xlink:href="#1038"/>
    </gml:Edge>
    <gml:Edge gml:id="2206">
      <gml:directedNode orientation="-" xlink:href="#1038"/>
      <gml:directedNode orientation="+" xlink:href="#1039"/>
    </gml:Edge>
    <gml:Edge gml:id="2207">
      <gml:directedNode orientation="-" xlink:href="#1039"/>
      <gml:directedNode orientation="+" xlink:href="#1036"/>
    </gml:Edge>
    <gml:Edge gml:id="2208">
      <gml:directedNode orientation="-" xlink:href="#1040"/>
      <gml:directedNode orientation="+" xlink:href="#1041"/>
    </gml:Edge>
    <gml:Edge gml:id="2209">
      <gml:directedNode orientation="-" xlink:href="#1041"/>
      <gml:directedNode orientation="+" xlink:href="#1042"/>
    </gml:Edge>
    <gml:Edge gml:id="2210">
      <gml:directedNode orientation="-" xlink:href="#1042"/>
      <gml:directedNode orientation="+" xlink:href="#1043"/>
    </gml:Edge>
    <gml:Edge gml:id="2211">
      <gml:directedNode orientation="-" xlink:href="#1043"/>
      <gml:directedNode orientation="+" xlink:href="#1040"/>
    </gml:Edge>
    <gml:Edge gml:id="2212">
      <gml:directedNode orientation="-" xlink:href="#1044"/>
      <gml:directedNode orientation="+" xlink:href="#1045"/>
    </gml:Edge>
    <gml:Edge gml:id="2213">
      <gml:directedNode orientation="-" xlink:href="#1045"/>
      <gml:directedNode orientation="+" xlink:href="#1046"/>
    </gml:Edge>
    <gml:Edge gml:id="2214">
      <gml:directedNode orientation="-" xlink:href="#1046"/>
      <gml:directedNode orientation="+" xlink:href="#1047"/>
    </gml:Edge>
    <gml:Edge gml:id="2215">
      <gml:directedNode orientation="-" xlink:href="#1047"/>
      <gml:directedNode orientation="+" xlink:href="#1044"/>
    </gml:Edge>
    <gml:Edge gml:id="2216">
      <gml:directedNode orientation="-" xlink:href="#1048"/>
      <gml:directedNode orientation="+" xlink:href="#1049"/>
    </gml:Edge>
    <gml:Edge gml:id="2217">
      <gml:directedNode orientation="-" xlink:href="#1049"/>
      <gml:directedNode orientation="+" xlink:href="#1050"/>
    </gml:Edge>
    <gml:Edge gml:id="2218">
      <gml:directedNode orientation="-" xlink:href="#1050"/>
      <gml:directedNode orientation="+" xlink:href="#1051"/>
    </gml:Edge>
    <gml:Edge gml:id="2219">
      <gml:directedNode orientation="-" xlink:href="#1051"/>
      <gml:directedNode orientation="+" xlink:href="#1048"/>
    </gml:Edge>
    <gml:Edge gml:id="2220">
      <gml:directedNode orientation="-" xlink:href="#1052"/>
      <gml:directedNode orientation="+" xlink:href="#1053"/>
    </gml:Edge>
    <gml:Edge gml:id="2221">
      <gml:directedNode orientation="-" xlink:href="#1053"/>
      <gml:directedNode orientation="+" xlink:href="#1054"/>
    </gml:Edge>
    <gml:Edge gml:id="2222">
      <gml:directedNode orientation="-" xlink:href="#1054"/>
      <gml:directedNode orientation="+" xlink:href="#1055"/>
    </gml:Edge>
    <gml:Edge gml:id="2223">
      <gml:directedNode orientation="-" xlink:href="#1055"/>
      <gml:directedNode orientation="+" xlink:href="#1052"/>
    </gml:Edge>
    <gml:Edge gml:id="2224">
      <gml:directedNode orientation="-" xlink:href="#1056"/>
      <gml:directedNode orientation="+" xlink:href="#1057"/>
    </gml:Edge>
    <gml:Edge gml:id="2225">
      <gml:directedNode orientation="-" xlink:href="#1057"/>
      <gml:directedNode orientation="+" xlink:href="#1058"/>
    </gml:Edge>
    <gml:Edge gml:id="2226">
      <gml:directedNode orientation="-" xlink:href="#1058"/>
      <gml:directedNode orientation="+" xlink:href="#1059"/>
    </gml:Edge>
    <gml:Edge gml:id="2227">
      <gml:directedNode orientation="-" xlink:href="#1059"/>
      <gml:directedNode orientation="+" xlink:href="#1056"/>
    </gml:Edge>
    <gml:Edge gml:id="2228">
      <gml:directedNode orientation="-" xlink:href="#865"/>
      <gml:directedNode orientation="+" xlink:href="#868"/>
    </gml:Edge>
    <gml:Edge gml:id="2229">
      <gml:directedNode orientation="-" xlink:href="#871"/>
      <gml:directedNode orientation="+" xlink:href="#15"/>
    </gml:Edge>
    <gml:Edge gml:id="2230">
      <gml:directedNode orientation="-" xlink:href="#14"/>
      <gml:directedNode orientation="+" xlink:href="#7"/>
    </gml:Edge>
    <gml:Edge gml:id="2231">
      <gml:directedNode orientation="-" xlink:href="#6"/>
      <gml:directedNode orientation="+" xlink:href="#866"/>
    </gml:Edge>
    <gml:Edge gml:id="2232">
      <gml:directedNode orientation="-" xlink:href="#869"/>
      <gml:directedNode orientation="+" xlink:href="#872"/>
    </gml:Edge>
    <gml:Edge gml:id="2233">
      <gml:directedNode orientation="-" xlink:href="#875"/>
      <gml:directedNode orientation="+" xlink:href="#39"/>
    </gml:Edge>
    <gml:Edge gml:id="2234">
      <gml:directedNode orientation="-" xlink:href="#38"/>
      <gml:directedNode orientation="+" xlink:href="#31"/>
    </gml:Edge>
    <gml:Edge gml:id="2235">
      <gml:directedNode orientation="-" xlink:href="#30"/>
      <gml:directedNode orientation="+" xlink:href="#870"/>
    </gml:Edge>
    <gml:Edge gml:id="2236">
      <gml:directedNode orientation="-" xlink:href="#873"/>
      <gml:directedNode orientation="+" xlink:href="#876"/>
    </gml:Edge>
    <gml:Edge gml:id="2237">
      <gml:directedNode orientation="-" xlink:href="#879"/>
      <gml:directedNode orientation="+" xlink:href="#63"/>
    </gml:Edge>
    <gml:Edge gml:id="2238">
      <gml:directedNode orientation="-" xlink:href="#62"/>
      <gml:directedNode orientation="+" xlink:href="#55"/>
    </gml:Edge>
    <gml:Edge gml:id="2239">
      <gml:directedNode orientation="-" xlink:href="#54"/>
      <gml:directedNode orientation="+" xlink:href="#874"/>
    </gml:Edge>
    <gml:Edge gml:id="2240">
      <gml:directedNode orientation="-" xlink:href="#877"/>
      <gml:directedNode orientation="+" xlink:href="#880"/>
    </gml:Edge>
    <gml:Edge gml:id="2241">
      <gml:directedNode orientation="-" xlink:href="#883"/>
      <gml:directedNode orientation="+" xlink:href="#87"/>
    </gml:Edge>
    <gml:Edge gml:id="2242">
      <gml:directedNode orientation="-" xlink:href="#86"/>
      <gml:directedNode orientation="+" xlink:href="#79"/>
    </gml:Edge>
    <gml:Edge gml:id="2243">
      <gml:directedNode orientation="-" xlink:href="#78"/>
      <gml:directedNode orientation="+" xlink:href="#878"/>
    </gml:Edge>
    <gml:Edge gml:id="2244">
      <gml:directedNode orientation="-" xlink:href="#881"/>
      <gml:directedNode orientation="+" xlink:href="#884"/>
    </gml:Edge>
    <gml:Edge gml:id="2245">
      <gml:directedNode orientation="-" xlink:href="#887"/>
      <gml:directedNode orientation="+" xlink:href="#111"/>
    </gml:Edge>
    <gml:Edge gml:id="2246">
      <gml:directedNode orientation="-" xlink:href="#110"/>
      <gml:directedNode orientation="+" xlink:href="#103"/>
    </gml:Edge>
    <gml:Edge gml:id="2247">
      <gml:directedNode orientation="-" xlink:href="#102"/>
      <gml:directedNode orientation="+" xlink:href="#882"/>
    </gml:Edge>
    <gml:Edge gml:id="2248">
      <gml:directedNode orientation="-" xlink:href="#885"/>
      <gml:directedNode orientation="+" xlink:href="#888"/>
    </gml:Edge>
    <gml:Edge gml:id="2249">
      <gml:directedNode orientation="-" xlink:href="#891"/>
      <gml:directedNode orientation="+" xlink:href="#135"/>
    </gml:Edge>
    <gml:Edge gml:id="2250">
      <gml:directedNode orientation="-" xlink:href="#134"/>
      <gml:directedNode orientation="+" xlink:href="#127"/>
    </gml:Edge>
    <gml:Edge gml:id="2251">
      <gml:directedNode orientation="-" xlink:href="#126"/>
      <gml:directedNode orientation="+" xlink:href="#886"/>
    </gml:Edge>
    <gml:Edge gml:id="2252">
      <gml:directedNode orientation="-" xlink:href="#893"/>
      <gml:directedNode orientation="+" xlink:href="#23"/>
    </gml:Edge>
    <gml:Edge gml:id="2253">
      <gml:directedNode orientation="-" xlink:href="#22"/>
      <gml:directedNode orientation="+" xlink:href="#896"/>
    </gml:Edge>
    <gml:Edge gml:id="2254">
      <gml:directedNode orientation="-" xlink:href="#899"/>
      <gml:directedNode orientation="+" xlink:href="#159"/>
    </gml:Edge>
    <gml:Edge gml:id="2255">
      <gml:directedNode orientation="-" xlink:href="#158"/>
      <gml:directedNode orientation="+" xlink:href="#151"/>
    </gml:Edge>
    <gml:Edge gml:id="2256">
      <gml:directedNode orientation="-" xlink:href="#150"/>
      <gml:directedNode orientation="+" xlink:href="#894"/>
    </gml:Edge>
    <gml:Edge gml:id="2257">
      <gml:directedNode orientation="-" xlink:href="#897"/>
      <gml:directedNode orientation="+" xlink:href="#47"/>
    </gml:Edge>
    <gml:Edge gml:id="2258">
      <gml:directedNode orientation="-" xlink:href="#46"/>
      <gml:directedNode orientation="+" xlink:href="#900"/>
    </gml:Edge>
    <gml:Edge gml:id="2259">
      <gml:directedNode orientation="-" xlink:href="#903"/>
      <gml:directedNode orientation="+" xlink:href="#183"/>
    </gml:Edge>
    <gml:Edge gml:id="2260">
      <gml:directedNode orientation="-" xlink:href="#182"/>
      <gml:directedNode orientation="+" xlink:href="#175"/>
    </gml:Edge>
    <gml:Edge gml:id="2261">
      <gml:directedNode orientation="-" xlink:href="#174"/>
      <gml:directedNode orientation="+" xlink:href="#898"/>
    </gml:Edge>
    <gml:Edge gml:id="2262">
      <gml:directedNode orientation="-" xlink:href="#901"/>
      <gml:directedNode orientation="+" xlink:href="#71"/>
    </gml:Edge>
    <gml:Edge gml:id="2263">
      <gml:directedNode orientation="-" xlink:href="#70"/>
      <gml:directedNode orientation="+" xlink:href="#904"/>
    </gml:Edge>
    <gml:Edge gml:id="2264">
      <gml:directedNode orientation="-" xlink:href="#907"/>
      <gml:directedNode orientation="+" xlink:href="#207"/>
    </gml:Edge>
    <gml:Edge gml:id="2265">
      <gml:directedNode orientation="-" xlink:href="#206"/>
      <gml:directedNode orientation="+" xlink:href="#199"/>
    </gml:Edge>
    <gml:Edge gml:id="2266">
      <gml:directedNode orientation="-" xlink:href="#198"/>
      <gml:directedNode orientation="+" xlink:href="#902"/>
    </gml:Edge>
    <gml:Edge gml:id="2267">
      <gml:directedNode orientation="-" xlink:href="#905"/>
      <gml:directedNode orientation="+" xlink:href="#95"/>
    </gml:Edge>
    <gml:Edge gml:id="2268">
      <gml:directedNode orientation="-" xlink:href="#94"/>
      <gml:directedNode orientation="+" xlink:href="#908"/>
    </gml:Edge>
    <gml:Edge gml:id="2269">
      <gml:directedNode orientation="-" xlink:href="#911"/>
      <gml:directedNode orientation="+" xlink:href="#231"/>
    </gml:Edge>
    <gml:Edge gml:id="2270">
      <gml:directedNode orientation="-" xlink:href="#230"/>
      <gml:directedNode orientation="+" xlink:href="#223"/>
    </gml:Edge>
    <gml:Edge gml:id="2271">
      <gml:directedNode orientation="-" xlink:href="#222"/>
      <gml:directedNode orientation="+" xlink:href="#906"/>
    </gml:Edge>
    <gml:Edge gml:id="2272">
      <gml:directedNode orientation="-" xlink:href="#909"/>
      <gml:directedNode orientation="+" xlink:href="#119"/>
    </gml:Edge>
    <gml:Edge gml:id="2273">
      <gml:directedNode orientation="-" xlink:href="#118"/>
      <gml:directedNode orientation="+" xlink:href="#912"/>
    </gml:Edge>
    <gml:Edge gml:id="2274">
      <gml:directedNode orientation="-" xlink:href="#915"/>
      <gml:directedNode orientation="+" xlink:href="#255"/>
    </gml:Edge>
    <gml:Edge gml:id="2275">
      <gml:directedNode orientation="-" xlink:href="#254"/>
      <gml:directedNode orientation="+" xlink:href="#247"/>
    </gml:Edge>
    <gml:Edge gml:id="2276">
      <gml:directedNode orientation="-" xlink:href="#246"/>
      <gml:directedNode orientation="+" xlink:href="#910"/>
    </gml:Edge>
    <gml:Edge gml:id="2277">
      <gml:directedNode orientation="-" xlink:href="#913"/>
      <gml:directedNode orientation="+" xlink:href="#143"/>
    </gml:Edge>
    <gml:Edge gml:id="2278">
      <gml:directedNode orientation="-" xlink:href="#142"/>
      <gml:directedNode orientation="+" xlink:href="#916"/>
    </gml:Edge>
    <gml:Edge gml:id="2279">
      <gml:directedNode orientation="-" xlink:href="#919"/>
      <gml:directedNode orientation="+" xlink:href="#279"/>
    </gml:Edge>
    <gml:Edge gml:id="2280">
      <gml:directedNode orientation="-" xlink:href="#278"/>
      <gml:directedNode orientation="+" xlink:href="#271"/>
    </gml:Edge>
    <gml:Edge gml:id="2281">
      <gml:directedNode orientation="-" xlink:href="#270"/>
      <gml:directedNode orientation="+" xlink:href="#914"/>
    </gml:Edge>
    <gml:Edge gml:id="2282">
      <gml:directedNode orientation="-" xlink:href="#921"/>
      <gml:directedNode orientation="+" xlink:href="#167"/>
    </gml:Edge>
    <gml:Edge gml:id="2283">
      <gml:directedNode orientation="-" xlink:href="#166"/>
      <gml:directedNode orientation="+" xlink:href="#924"/>
    </gml:Edge>
    <gml:Edge gml:id="2284">
      <gml:directedNode orientation="-" xlink:href="#927"/>
      <gml:directedNode orientation="+" xlink:href="#303"/>
    </gml:Edge>
    <gml:Edge gml:id="2285">
      <gml:directedNode orientation="-" xlink:href="#302"/>
      <gml:directedNode orientation="+" xlink:href="#295"/>
    </gml:Edge>
    <gml:Edge gml:id="2286">
      <gml:directedNode orientation="-" xlink:href="#294"/>
      <gml:directedNode orientation="+" xlink:href="#922"/>
    </gml:Edge>
    <gml:Edge gml:id="2287">
      <gml:directedNode orientation="-" xlink:href="#925"/>
      <gml:directedNode orientation="+" xlink:href="#191"/>
    </gml:Edge>
    <gml:Edge gml:id="2288">
      <gml:directedNode orientation="-" xlink:href="#190"/>
      <gml:directedNode orientation="+" xlink:href="#928"/>
    </gml:Edge>
    <gml:Edge gml:id="2289">
      <gml:directedNode orientation="-" xlink:href="#931"/>
      <gml:directedNode orientation="+" xlink:href="#327"/>
    </gml:Edge>
    <gml:Edge gml:id="2290">
      <gml:directedNode orientation="-" xlink:href="#326"/>
      <gml:directedNode orientation="+" xlink:href="#319"/>
    </gml:Edge>
    <gml:Edge gml:id="2291">
      <gml:directedNode orientation="-" xlink:href="#318"/>
      <gml:directedNode orientation="+" xlink:href="#926"/>
    </gml:Edge>
    <gml:Edge gml:id="2292">
      <gml:directedNode orientation="-" xlink:href="#929"/>
      <gml:directedNode orientation="+" xlink:href="#215"/>
    </gml:Edge>
    <gml:Edge gml:id="2293">
      <gml:directedNode orientation="-" xlink:href="#214"/>
      <gml:directedNode orientation="+" xlink:href="#932"/>
    </gml:Edge>
    <gml:Edge gml:id="2294">
      <gml:directedNode orientation="-" xlink:href="#935"/>
      <gml:directedNode orientation="+" xlink:href="#351"/>
    </gml:Edge>
    <gml:Edge gml:id="2295">
      <gml:directedNode orientation="-" xlink:href="#350"/>
      <gml:directedNode orientation="+" xlink:href="#343"/>
    </gml:Edge>
    <gml:Edge gml:id="2296">
      <gml:directedNode orientation="-" xlink:href="#342"/>
      <gml:directedNode orientation="+" xlink:href="#930"/>
    </gml:Edge>
    <gml:Edge gml:id="2297">
      <gml:directedNode orientation="-" xlink:href="#933"/>
      <gml:directedNode orientation="+" xlink:href="#239"/>
    </gml:Edge>
    <gml:Edge gml:id="2298">
      <gml:directedNode orientation="-" xlink:href="#238"/>
      <gml:directedNode orientation="+" xlink:href="#936"/>
    </gml:Edge>
    <gml:Edge gml:id="2299">
      <gml:directedNode orientation="-" xlink:href="#939"/>
      <gml:directedNode orientation="+" xlink:href="#375"/>
    </gml:Edge>
    <gml:Edge gml:id="2300">
      <gml:directedNode orientation="-" xlink:href="#374"/>
      <gml:directedNode orientation="+" xlink:href="#367"/>
    </gml:Edge>
    <gml:Edge gml:id="2301">
      <gml:directedNode orientation="-" xlink:href="#366"/>
      <gml:directedNode orientation="+" xlink:href="#934"/>
    </gml:Edge>
    <gml:Edge gml:id="2302">
      <gml:directedNode orientation="-" xlink:href="#937"/>
      <gml:directedNode orientation="+" xlink:href="#263"/>
    </gml:Edge>
    <gml:Edge gml:id="2303">
      <gml:directedNode orientation="-" xlink:href="#262"/>
      <gml:directedNode orientation="+" xlink:href="#940"/>
    </gml:Edge>
    <gml:Edge gml:id="2304">
      <gml:directedNode orientation="-" xlink:href="#943"/>
      <gml:directedNode orientation="+" xlink:href="#399"/>
    </gml:Edge>
    <gml:Edge gml:id="2305">
      <gml:directedNode orientation="-" xlink:href="#398"/>
      <gml:directedNode orientation="+" xlink:href="#391"/>
    </gml:Edge>
    <gml:Edge gml:id="2306">
      <gml:directedNode orientation="-" xlink:href="#390"/>
      <gml:directedNode orientation="+" xlink:href="#938"/>
    </gml:Edge>
    <gml:Edge gml:id="2307">
      <gml:directedNode orientation="-" xlink:href="#941"/>
      <gml:directedNode orientation="+" xlink:href="#287"/>
    </gml:Edge>
    <gml:Edge gml:id="2308">
      <gml:directedNode orientation="-" xlink:href="#286"/>
      <gml:directedNode orientation="+" xlink:href="#944"/>
    </gml:Edge>
    <gml:Edge gml:id="2309">
      <gml:directedNode orientation="-" xlink:href="#947"/>
      <gml:directedNode orientation="+" xlink:href="#423"/>
    </gml:Edge>
    <gml:Edge gml:id="2310">
      <gml:directedNode orientation="-" xlink:href="#422"/>
      <gml:directedNode orientation="+" xlink:href="#415"/>
    </gml:Edge>
    <gml:Edge gml:id="2311">
      <gml:directedNode orientation="-" xlink:href="#414"/>
      <gml:directedNode orientation="+" xlink:href="#942"/>
    </gml:Edge>
    <gml:Edge gml:id="2312">
      <gml:directedNode orientation="-" xlink:href="#949"/>
      <gml:directedNode orientation="+" xlink:href="#311"/>
    </gml:Edge>
    <gml:Edge gml:id="2313">
      <gml:directedNode orientation="-" xlink:href="#310"/>
      <gml:directedNode orientation="+" xlink:href="#952"/>
    </gml:Edge>
    <gml:Edge gml:id="2314">
      <gml:directedNode orientation="-" xlink:href="#955"/>
      <gml:directedNode orientation="+" xlink:href="#447"/>
    </gml:Edge>
    <gml:Edge gml:id="2315">
      <gml:directedNode orientation="-" xlink:href="#446"/>
      <gml:directedNode orientation="+" xlink:href="#439"/>
    </gml:Edge>
    <gml:Edge gml:id="2316">
      <gml:directedNode orientation="-" xlink:href="#438"/>
      <gml:directedNode orientation="+" xlink:href="#950"/>
    </gml:Edge>
    <gml:Edge gml:id="2317">
      <gml:directedNode orientation="-" xlink:href="#953"/>
      <gml:directedNode orientation="+" xlink:href="#335"/>
    </gml:Edge>
    <gml:Edge gml:id="2318">
      <gml:directedNode orientation="-" xlink:href="#334"/>
      <gml:directedNode orientation="+" xlink:href="#956"/>
    </gml:Edge>
    <gml:Edge gml:id="2319">
      <gml:directedNode orientation="-" xlink:href="#959"/>
      <gml:directedNode orientation="+" xlink:href="#471"/>
    </gml:Edge>
    <gml:Edge gml:id="2320">
      <gml:directedNode orientation="-" xlink:href="#470"/>
      <gml:directedNode orientation="+" xlink:href="#463"/>
    </gml:Edge>
    <gml:Edge gml:id="2321">
      <gml:directedNode orientation="-" xlink:href="#462"/>
      <gml:directedNode orientation="+" xlink:href="#954"/>
    </gml:Edge>
    <gml:Edge gml:id="2322">
      <gml:directedNode orientation="-" xlink:href="#957"/>
      <gml:directedNode orientation="+" xlink:href="#359"/>
    </gml:Edge>
    <gml:Edge gml:id="2323">
      <gml:directedNode orientation="-" xlink:href="#358"/>
      <gml:directedNode orientation="+" xlink:href="#960"/>
    </gml:Edge>
    <gml:Edge gml:id="2324">
      <gml:directedNode orientation="-" xlink:href="#963"/>
      <gml:directedNode orientation="+" xlink:href="#495"/>
    </gml:Edge>
    <gml:Edge gml:id="2325">
      <gml:directedNode orientation="-" xlink:href="#494"/>
      <gml:directedNode orientation="+" xlink:href="#487"/>
    </gml:Edge>
    <gml:Edge gml:id="2326">
      <gml:directedNode orientation="-" xlink:href="#486"/>
      <gml:directedNode orientation="+" xlink:href="#958"/>
    </gml:Edge>
    <gml:Edge gml:id="2327">
      <gml:directedNode orientation="-" xlink:href="#961"/>
      <gml:directedNode orientation="+" xlink:href="#383"/>
    </gml:Edge>
    <gml:Edge gml:id="2328">
      <gml:directedNode orientation="-" xlink:href="#382"/>
      <gml:directedNode orientation="+" xlink:href="#964"/>
    </gml:Edge>
    <gml:Edge gml:id="2329">
      <gml:directedNode orientation="-" xlink:href="#967"/>
      <gml:directedNode orientation="+" xlink:href="#519"/>
    </gml:Edge>
    <gml:Edge gml:id="2330">
      <gml:directedNode orientation="-" xlink:href="#518"/>
      <gml:directedNode orientation="+" xlink:href="#511"/>
    </gml:Edge>
    <gml:Edge gml:id="2331">
      <gml:directedNode orientation="-" xlink:href="#510"/>
      <gml:directedNode orientation="+" xlink:href="#962"/>
    </gml:Edge>
    <gml:Edge gml:id="2332">
      <gml:directedNode orientation="-" xlink:href="#965"/>
      <gml:directedNode orientation="+" xlink:href="#407"/>
    </gml:Edge>
    <gml:Edge gml:id="2333">
      <gml:directedNode orientation="-" xlink:href="#406"/>
      <gml:directedNode orientation="+" xlink:href="#968"/>
    </gml:Edge>
    <gml:Edge gml:id="2334">
      <gml:directedNode orientation="-" xlink:href="#971"/>
      <gml:directedNode orientation="+" xlink:href="#543"/>
    </gml:Edge>
    <gml:Edge gml:id="2335">
      <gml:directedNode orientation="-" xlink:href="#542"/>
      <gml:directedNode orientation="+" xlink:href="#535"/>
    </gml:Edge>
    <gml:Edge gml:id="2336">
      <gml:directedNode orientation="-" xlink:href="#534"/>
      <gml:directedNode orientation="+" xlink:href="#966"/>
    </gml:Edge>
    <gml:Edge gml:id="2337">
      <gml:directedNode orientation="-" xlink:href="#969"/>
      <gml:directedNode orientation="+" xlink:href="#431"/>
    </gml:Edge>
    <gml:Edge gml:id="2338">
      <gml:directedNode orientation="-" xlink:href="#430"/>
      <gml:directedNode orientation="+" xlink:href="#972"/>
    </gml:Edge>
    <gml:Edge gml:id="2339">
      <gml:directedNode orientation="-" xlink:href="#975"/>
      <gml:directedNode orientation="+" xlink:href="#567"/>
    </gml:Edge>
    <gml:Edge gml:id="2340">
      <gml:directedNode orientation="-" xlink:href="#566"/>
      <gml:directedNode orientation="+" xlink:href="#559"/>
    </gml:Edge>
    <gml:Edge gml:id="2341">
      <gml:directedNode orientation="-" xlink:href="#558"/>
      <gml:directedNode orientation="+" xlink:href="#970"/>
    </gml:Edge>
    <gml:Edge gml:id="2342">
      <gml:directedNode orientation="-" xlink:href="#977"/>
      <gml:directedNode orientation="+" xlink:href="#455"/>
    </gml:Edge>
    <gml:Edge gml:id="2343">
      <gml:directedNode orientation="-" xlink:href="#454"/>
      <gml:directedNode orientation="+" xlink:href="#980"/>
    </gml:Edge>
    <gml:Edge gml:id="2344">
      <gml:directedNode orientation="-" xlink:href="#983"/>
      <gml:directedNode orientation="+" xlink:href="#591"/>
    </gml:Edge>
    <gml:Edge gml:id="2345">
      <gml:directedNode orientation="-" xlink:href="#590"/>
      <gml:directedNode orientation="+" xlink:href="#583"/>
    </gml:Edge>
    <gml:Edge gml:id="2346">
      <gml:directedNode orientation="-" xlink:href="#582"/>
      <gml:directedNode orientation="+" xlink:href="#978"/>
    </gml:Edge>
    <gml:Edge gml:id="2347">
      <gml:directedNode orientation="-" xlink:href="#981"/>
      <gml:directedNode orientation="+" xlink:href="#479"/>
    </gml:Edge>
    <gml:Edge gml:id="2348">
      <gml:directedNode orientation="-" xlink:href="#478"/>
      <gml:directedNode orientation="+" xlink:href="#984"/>
    </gml:Edge>
    <gml:Edge gml:id="2349">
      <gml:directedNode orientation="-" xlink:href="#987"/>
      <gml:directedNode orientation="+" xlink:href="#615"/>
    </gml:Edge>
    <gml:Edge gml:id="2350">
      <gml:directedNode orientation="-" xlink:href="#614"/>
      <gml:directedNode orientation="+" xlink:href="#607"/>
    </gml:Edge>
    <gml:Edge gml:id="2351">
      <gml:directedNode orientation="-" xlink:href="#606"/>
      <gml:directedNode orientation="+" xlink:href="#982"/>
    </gml:Edge>
    <gml:Edge gml:id="2352">
      <gml:directedNode orientation="-" xlink:href="#985"/>
      <gml:directedNode orientation="+" xlink:href="#503"/>
    </gml:Edge>
    <gml:Edge gml:id="2353">
      <gml:directedNode orientation="-" xlink:href="#502"/>
      <gml:directedNode orientation="+" xlink:href="#988"/>
    </gml:Edge>
    <gml:Edge gml:id="2354">
      <gml:directedNode orientation="-" xlink:href="#991"/>
      <gml:directedNode orientation="+" xlink:href="#639"/>
    </gml:Edge>
    <gml:Edge gml:id="2355">
      <gml:directedNode orientation="-" xlink:href="#638"/>
      <gml:directedNode orientation="+" xlink:href="#631"/>
    </gml:Edge>
    <gml:Edge gml:id="2356">
      <gml:directedNode orientation="-" xlink:href="#630"/>
      <gml:directedNode orientation="+" xlink:href="#986"/>
    </gml:Edge>
    <gml:Edge gml:id="2357">
      <gml:directedNode orientation="-" xlink:href="#989"/>
      <gml:directedNode orientation="+" xlink:href="#527"/>
    </gml:Edge>
    <gml:Edge gml:id="2358">
      <gml:directedNode orientation="-" xlink:href="#526"/>
      <gml:directedNode orientation="+" xlink:href="#992"/>
    </gml:Edge>
    <gml:Edge gml:id="2359">
      <gml:directedNode orientation="-" xlink:href="#995"/>
      <gml:directedNode orientation="+" xlink:href="#663"/>
    </gml:Edge>
    <gml:Edge gml:id="2360">
      <gml:directedNode orientation="-" xlink:href="#662"/>
      <gml:directedNode orientation="+" xlink:href="#655"/>
    </gml:Edge>
    <gml:Edge gml:id="2361">
      <gml:directedNode orientation="-" xlink:href="#654"/>
      <gml:directedNode orientation="+" xlink:href="#990"/>
    </gml:Edge>
    <gml:Edge gml:id="2362">
      <gml:directedNode orientation="-" xlink:href="#993"/>
      <gml:directedNode orientation="+" xlink:href="#551"/>
    </gml:Edge>
    <gml:Edge gml:id="2363">
      <gml:directedNode orientation="-" xlink:href="#550"/>
      <gml:directedNode orientation="+" xlink:href="#996"/>
    </gml:Edge>
    <gml:Edge gml:id="2364">
      <gml:directedNode orientation="-" xlink:href="#999"/>
      <gml:directedNode orientation="+" xlink:href="#687"/>
    </gml:Edge>
    <gml:Edge gml:id="2365">
      <gml:directedNode orientation="-" xlink:href="#686"/>
      <gml:directedNode orientation="+" xlink:href="#679"/>
    </gml:Edge>
    <gml:Edge gml:id="2366">
      <gml:directedNode orientation="-" xlink:href="#678"/>
      <gml:directedNode orientation="+" xlink:href="#994"/>
    </gml:Edge>
    <gml:Edge gml:id="2367">
      <gml:directedNode orientation="-" xlink:href="#997"/>
      <gml:directedNode orientation="+" xlink:href="#575"/>
    </gml:Edge>
    <gml:Edge gml:id="2368">
      <gml:directedNode orientation="-" xlink:href="#574"/>
      <gml:directedNode orientation="+" xlink:href="#1000"/>
    </gml:Edge>
    <gml:Edge gml:id="2369">
      <gml:directedNode orientation="-" xlink:href="#1003"/>
      <gml:directedNode orientation="+" xlink:href="#711"/>
    </gml:Edge>
    <gml:Edge gml:id="2370">
      <gml:directedNode orientation="-" xlink:href="#710"/>
      <gml:directedNode orientation="+" xlink:href="#703"/>
    </gml:Edge>
    <gml:Edge gml:id="2371">
      <gml:directedNode orientation="-" xlink:href="#702"/>
      <gml:directedNode orientation="+" xlink:href="#998"/>
    </gml:Edge>
    <gml:Edge gml:id="2372">
      <gml:directedNode orientation="-" xlink:href="#1005"/>
      <gml:directedNode orientation="+" xlink:href="#599"/>
    </gml:Edge>
    <gml:Edge gml:id="2373">
      <gml:directedNode orientation="-" xlink:href="#598"/>
      <gml:directedNode orientation="+" xlink:href="#1008"/>
    </gml:Edge>
    <gml:Edge gml:id="2374">
      <gml:directedNode orientation="-" xlink:href="#1011"/>
      <gml:directedNode orientation="+" xlink:href="#735"/>
    </gml:Edge>
    <gml:Edge gml:id="2375">
      <gml:directedNode orientation="-" xlink:href="#734"/>
      <gml:directedNode orientation="+" xlink:href="#727"/>
    </gml:Edge>
    <gml:Edge gml:id="2376">
      <gml:directedNode orientation="-" xlink:href="#726"/>
      <gml:directedNode orientation="+" xlink:href="#1006"/>
    </gml:Edge>
    <gml:Edge gml:id="2377">
      <gml:directedNode orientation="-" xlink:href="#1009"/>
      <gml:directedNode orientation="+" xlink:href="#623"/>
    </gml:Edge>
    <gml:Edge gml:id="2378">
      <gml:directedNode orientation="-" xlink:href="#622"/>
      <gml:directedNode orientation="+" xlink:href="#1012"/>
    </gml:Edge>
    <gml:Edge gml:id="2379">
      <gml:directedNode orientation="-" xlink:href="#1015"/>
      <gml:directedNode orientation="+" xlink:href="#759"/>
    </gml:Edge>
    <gml:Edge gml:id="2380">
      <gml:directedNode orientation="-" xlink:href="#758"/>
      <gml:directedNode orientation="+" xlink:href="#751"/>
    </gml:Edge>
    <gml:Edge gml:id="2381">
      <gml:directedNode orientation="-" xlink:href="#750"/>
      <gml:directedNode orientation="+" xlink:href="#1010"/>
    </gml:Edge>
    <gml:Edge gml:id="2382">
      <gml:directedNode orientation="-" xlink:href="#1013"/>
      <gml:directedNode orientation="+" xlink:href="#647"/>
    </gml:Edge>
    <gml:Edge gml:id="2383">
      <gml:directedNode orientation="-" xlink:href="#646"/>
      <gml:directedNode orientation="+" xlink:href="#1016"/>
    </gml:Edge>
    <gml:Edge gml:id="2384">
      <gml:directedNode orientation="-" xlink:href="#1019"/>
      <gml:directedNode orientation="+" xlink:href="#783"/>
    </gml:Edge>
    <gml:Edge gml:id="2385">
      <gml:directedNode orientation="-" xlink:href="#782"/>
      <gml:directedNode orientation="+" xlink:href="#775"/>
    </gml:Edge>
    <gml:Edge gml:id="2386">
      <gml:directedNode orientation="-" xlink:href="#774"/>
      <gml:directedNode orientation="+" xlink:href="#1014"/>
    </gml:Edge>
    <gml:Edge gml:id="2387">
      <gml:directedNode orientation="-" xlink:href="#1017"/>
      <gml:directedNode orientation="+" xlink:href="#671"/>
    </gml:Edge>
    <gml:Edge gml:id="2388">
      <gml:directedNode orientation="-" xlink:href="#670"/>
      <gml:directedNode orientation="+" xlink:href="#1020"/>
    </gml:Edge>
    <gml:Edge gml:id="2389">
      <gml:directedNode orientation="-" xlink:href="#1023"/>
      <gml:directedNode orientation="+" xlink:href="#807"/>
    </gml:Edge>
    <gml:Edge gml:id="2390">
      <gml:directedNode orientation="-" xlink:href="#806"/>
      <gml:directedNode orientation="+" xlink:href="#799"/>
    </gml:Edge>
    <gml:Edge gml:id="2391">
      <gml:directedNode orientation="-" xlink:href="#798"/>
      <gml:directedNode orientation="+" xlink:href="#1018"/>
    </gml:Edge>
    <gml:Edge gml:id="2392">
      <gml:directedNode orientation="-" xlink:href="#1021"/>
      <gml:directedNode orientation="+" xlink:href="#695"/>
    </gml:Edge>
    <gml:Edge gml:id="2393">
      <gml:directedNode orientation="-" xlink:href="#694"/>
      <gml:directedNode orientation="+" xlink:href="#1024"/>
    </gml:Edge>
    <gml:Edge gml:id="2394">
      <gml:directedNode orientation="-" xlink:href="#1027"/>
      <gml:directedNode orientation="+" xlink:href="#831"/>
    </gml:Edge>
    <gml:Edge gml:id="2395">
      <gml:directedNode orientation="-" xlink:href="#830"/>
      <gml:directedNode orientation="+" xlink:href="#823"/>
    </gml:Edge>
    <gml:Edge gml:id="2396">
      <gml:directedNode orientation="-" xlink:href="#822"/>
      <gml:directedNode orientation="+" xlink:href="#1022"/>
    </gml:Edge>
    <gml:Edge gml:id="2397">
      <gml:directedNode orientation="-" xlink:href="#1025"/>
      <gml:directedNode orientation="+" xlink:href="#719"/>
    </gml:Edge>
    <gml:Edge gml:id="2398">
      <gml:directedNode orientation="-" xlink:href="#718"/>
      <gml:directedNode orientation="+" xlink:href="#1028"/>
    </gml:Edge>
    <gml:Edge gml:id="2399">
      <gml:directedNode orientation="-" xlink:href="#1031"/>
      <gml:directedNode orientation="+" xlink:href="#855"/>
    </gml:Edge>
    <gml:Edge gml:id="2400">
      <gml:directedNode orientation="-" xlink:href="#854"/>
      <gml:directedNode orientation="+" xlink:href="#847"/>
    </gml:Edge>
    <gml:Edge gml:id="2401">
      <gml:directedNode orientation="-" xlink:href="#846"/>
      <gml:directedNode orientation="+" xlink:href="#1026"/>
    </gml:Edge>
    <gml:Edge gml:id="2402">
      <gml:directedNode orientation="-" xlink:href="#1033"/>
      <gml:directedNode orientation="+" xlink:href="#743"/>
    </gml:Edge>
    <gml:Edge gml:id="2403">
      <gml:directedNode orientation="-" xlink:href="#742"/>
      <gml:directedNode orientation="+" xlink:href="#1036"/>
    </gml:Edge>
    <gml:Edge gml:id="2404">
      <gml:directedNode orientation="-" xlink:href="#1039"/>
      <gml:directedNode orientation="+" xlink:href="#1034"/>
    </gml:Edge>
    <gml:Edge gml:id="2405">
      <gml:directedNode orientation="-" xlink:href="#1037"/>
      <gml:directedNode orientation="+" xlink:href="#767"/>
    </gml:Edge>
    <gml:Edge gml:id="2406">
      <gml:directedNode orientation="-" xlink:href="#766"/>
      <gml:directedNode orientation="+" xlink:href="#1040"/>
    </gml:Edge>
    <gml:Edge gml:id="2407">
      <gml:directedNode orientation="-" xlink:href="#1043"/>
      <gml:directedNode orientation="+" xlink:href="#1038"/>
    </gml:Edge>
    <gml:Edge gml:id="2408">
      <gml:directedNode orientation="-" xlink:href="#1041"/>
      <gml:directedNode orientation="+" xlink:href="#791"/>
    </gml:Edge>
    <gml:Edge gml:id="2409">
      <gml:directedNode orientation="-" xlink:href="#790"/>
      <gml:directedNode orientation="+" xlink:href="#1044"/>
    </gml:Edge>
    <gml:Edge gml:id="2410">
      <gml:directedNode orientation="-" xlink:href="#1047"/>
      <gml:directedNode orientation="+" xlink:href="#1042"/>
    </gml:Edge>
    <gml:Edge gml:id="2411">
      <gml:directedNode orientation="-" xlink:href="#1045"/>
      <gml:directedNode orientation="+" xlink:href="#815"/>
    </gml:Edge>
    <gml:Edge gml:id="2412">
      <gml:directedNode orientation="-" xlink:href="#814"/>
      <gml:directedNode orientation="+" xlink:href="#1048"/>
    </gml:Edge>
    <gml:Edge gml:id="2413">
      <gml:directedNode orientation="-" xlink:href="#1051"/>
      <gml:directedNode orientation="+" xlink:href="#1046"/>
    </gml:Edge>
    <gml:Edge gml:id="2414">
      <gml:directedNode orientation="-" xlink:href="#1049"/>
      <gml:directedNode orientation="+" xlink:href="#839"/>
    </gml:Edge>
    <gml:Edge gml:id="2415">
      <gml:directedNode orientation="-" xlink:href="#838"/>
      <gml:directedNode orientation="+" xlink:href="#1052"/>
    </gml:Edge>
    <gml:Edge gml:id="2416">
      <gml:directedNode orientation="-" xlink:href="#1055"/>
      <gml:directedNode orientation="+" xlink:href="#1050"/>
    </gml:Edge>
    <gml:Edge gml:id="2417">
      <gml:directedNode orientation="-" xlink:href="#1053"/>
      <gml:directedNode orientation="+" xlink:href="#863"/>
    </gml:Edge>
    <gml:Edge gml:id="2418">
      <gml:directedNode orientation="-" xlink:href="#862"/>
      <gml:directedNode orientation="+" xlink:href="#1056"/>
    </gml:Edge>
    <gml:Edge gml:id="2419">
      <gml:directedNode orientation="-" xlink:href="#1059"/>
      <gml:directedNode orientation="+" xlink:href="#1054"/>
    </gml:Edge>
    <gml:Edge gml:id="2420">
      <gml:directedNode orientation="-" xlink:href="#866"/>
      <gml:directedNode orientation="+" xlink:href="#893"/>
    </gml:Edge>
    <gml:Edge gml:id="2421">
      <gml:directedNode orientation="-" xlink:href="#892"/>
      <gml:directedNode orientation="+" xlink:href="#867"/>
    </gml:Edge>
    <gml:Edge gml:id="2422">
      <gml:directedNode orientation="-" xlink:href="#870"/>
      <gml:directedNode orientation="+" xlink:href="#897"/>
    </gml:Edge>
    <gml:Edge gml:id="2423">
      <gml:directedNode orientation="-" xlink:href="#896"/>
      <gml:directedNode orientation="+" xlink:href="#871"/>
    </gml:Edge>
    <gml:Edge gml:id="2424">
      <gml:directedNode orientation="-" xlink:href="#874"/>
      <gml:directedNode orientation="+" xlink:href="#901"/>
    </gml:Edge>
    <gml:Edge gml:id="2425">
      <gml:directedNode orientation="-" xlink:href="#900"/>
      <gml:directedNode orientation="+" xlink:href="#875"/>
    </gml:Edge>
    <gml:Edge gml:id="2426">
      <gml:directedNode orientation="-" xlink:href="#878"/>
      <gml:directedNode orientation="+" xlink:href="#905"/>
    </gml:Edge>
    <gml:Edge gml:id="2427">
      <gml:directedNode orientation="-" xlink:href="#904"/>
      <gml:directedNode orientation="+" xlink:href="#879"/>
    </gml:Edge>
    <gml:Edge gml:id="2428">
      <gml:directedNode orientation="-" xlink:href="#882"/>
      <gml:directedNode orientation="+" xlink:href="#909"/>
    </gml:Edge>
    <gml:Edge gml:id="2429">
      <gml:directedNode orientation="-" xlink:href="#908"/>
      <gml:directedNode orientation="+" xlink:href="#883"/>
    </gml:Edge>
    <gml:Edge gml:id="2430">
      <gml:directedNode orientation="-" xlink:href="#886"/>
      <gml:directedNode orientation="+" xlink:href="#913"/>
    </gml:Edge>
    <gml:Edge gml:id="2431">
      <gml:directedNode orientation="-" xlink:href="#912"/>
      <gml:directedNode orientation="+" xlink:href="#887"/>
    </gml:Edge>
    <gml:Edge gml:id="2432">
      <gml:directedNode orientation="-" xlink:href="#890"/>
      <gml:directedNode orientation="+" xlink:href="#917"/>
    </gml:Edge>
    <gml:Edge gml:id="2433">
      <gml:directedNode orientation="-" xlink:href="#916"/>
      <gml:directedNode orientation="+" xlink:href="#891"/>
    </gml:Edge>
    <gml:Edge gml:id="2434">
      <gml:directedNode orientation="-" xlink:href="#894"/>
      <gml:directedNode orientation="+" xlink:href="#921"/>
    </gml:Edge>
    <gml:Edge gml:id="2435">
      <gml:directedNode orientation="-" xlink:href="#920"/>
      <gml:directedNode orientation="+" xlink:href="#895"/>
    </gml:Edge>
    <gml:Edge gml:id="2436">
      <gml:directedNode orientation="-" xlink:href="#898"/>
      <gml:directedNode orientation="+" xlink:href="#925"/>
    </gml:Edge>
    <gml:Edge gml:id="2437">
      <gml:directedNode orientation="-" xlink:href="#924"/>
      <gml:directedNode orientation="+" xlink:href="#899"/>
    </gml:Edge>
    <gml:Edge gml:id="2438">
      <gml:directedNode orientation="-" xlink:href="#902"/>
      <gml:directedNode orientation="+" xlink:href="#929"/>
    </gml:Edge>
    <gml:Edge gml:id="2439">
      <gml:directedNode orientation="-" xlink:href="#928"/>
      <gml:directedNode orientation="+" xlink:href="#903"/>
    </gml:Edge>
    <gml:Edge gml:id="2440">
      <gml:directedNode orientation="-" xlink:href="#906"/>
      <gml:directedNode orientation="+" xlink:href="#933"/>
    </gml:Edge>
    <gml:Edge gml:id="2441">
      <gml:directedNode orientation="-" xlink:href="#932"/>
      <gml:directedNode orientation="+" xlink:href="#907"/>
    </gml:Edge>
    <gml:Edge gml:id="2442">
      <gml:directedNode orientation="-" xlink:href="#910"/>
      <gml:directedNode orientation="+" xlink:href="#937"/>
    </gml:Edge>
    <gml:Edge gml:id="2443">
      <gml:directedNode orientation="-" xlink:href="#936"/>
      <gml:directedNode orientation="+" xlink:href="#911"/>
    </gml:Edge>
    <gml:Edge gml:id="2444">
      <gml:directedNode orientation="-" xlink:href="#914"/>
      <gml:directedNode orientation="+" xlink:href="#941"/>
    </gml:Edge>
    <gml:Edge gml:id="2445">
      <gml:directedNode orientation="-" xlink:href="#940"/>
      <gml:directedNode orientation="+" xlink:href="#915"/>
    </gml:Edge>
    <gml:Edge gml:id="2446">
      <gml:directedNode orientation="-" xlink:href="#918"/>
      <gml:directedNode orientation="+" xlink:href="#945"/>
    </gml:Edge>
    <gml:Edge gml:id="2447">
      <gml:directedNode orientation="-" xlink:href="#944"/>
      <gml:directedNode orientation="+" xlink:href="#919"/>
    </gml:Edge>
    <gml:Edge gml:id="2448">
      <gml:directedNode orientation="-" xlink:href="#922"/>
      <gml:directedNode orientation="+" xlink:href="#949"/>
    </gml:Edge>
    <gml:Edge gml:id="2449">
      <gml:directedNode orientation="-" xlink:href="#948"/>
      <gml:directedNode orientation="+" xlink:href="#923"/>
    </gml:Edge>
    <gml:Edge gml:id="2450">
      <gml:directedNode orientation="-" xlink:href="#926"/>
      <gml:directedNode orientation="+" xlink:href="#953"/>
    </gml:Edge>
    <gml:Edge gml:id="2451">
      <gml:directedNode orientation="-" xlink:href="#952"/>
      <gml:directedNode orientation="+" xlink:href="#927"/>
    </gml:Edge>
    <gml:Edge gml:id="2452">
      <gml:directedNode orientation="-" xlink:href="#930"/>
      <gml:directedNode orientation="+" xlink:href="#957"/>
    </gml:Edge>
    <gml:Edge gml:id="2453">
      <gml:directedNode orientation="-" xlink:href="#956"/>
      <gml:directedNode orientation="+" xlink:href="#931"/>
    </gml:Edge>
    <gml:Edge gml:id="2454">
      <gml:directedNode orientation="-" xlink:href="#934"/>
      <gml:directedNode orientation="+" xlink:href="#961"/>
    </gml:Edge>
    <gml:Edge gml:id="2455">
      <gml:directedNode orientation="-" xlink:href="#960"/>
      <gml:directedNode orientation="+" xlink:href="#935"/>
    </gml:Edge>
    <gml:Edge gml:id="2456">
      <gml:directedNode orientation="-" xlink:href="#938"/>
      <gml:directedNode orientation="+" xlink:href="#965"/>
    </gml:Edge>
    <gml:Edge gml:id="2457">
      <gml:directedNode orientation="-" xlink:href="#964"/>
      <gml:directedNode orientation="+" xlink:href="#939"/>
    </gml:Edge>
    <gml:Edge gml:id="2458">
      <gml:directedNode orientation="-" xlink:href="#942"/>
      <gml:directedNode orientation="+" xlink:href="#969"/>
    </gml:Edge>
    <gml:Edge gml:id="2459">
      <gml:directedNode orientation="-" xlink:href="#968"/>
      <gml:directedNode orientation="+" xlink:href="#943"/>
    </gml:Edge>
    <gml:Edge gml:id="2460">
      <gml:directedNode orientation="-" xlink:href="#946"/>
      <gml:directedNode orientation="+" xlink:href="#973"/>
    </gml:Edge>
    <gml:Edge gml:id="2461">
      <gml:directedNode orientation="-" xlink:href="#972"/>
      <gml:directedNode orientation="+" xlink:href="#947"/>
    </gml:Edge>
    <gml:Edge gml:id="2462">
      <gml:directedNode orientation="-" xlink:href="#950"/>
      <gml:directedNode orientation="+" xlink:href="#977"/>
    </gml:Edge>
    <gml:Edge gml:id="2463">
      <gml:directedNode orientation="-" xlink:href="#976"/>
      <gml:directedNode orientation="+" xlink:href="#951"/>
    </gml:Edge>
    <gml:Edge gml:id="2464">
      <gml:directedNode orientation="-" xlink:href="#954"/>
      <gml:directedNode orientation="+" xlink:href="#981"/>
    </gml:Edge>
    <gml:Edge gml:id="2465">
      <gml:directedNode orientation="-" xlink:href="#980"/>
      <gml:directedNode orientation="+" xlink:href="#955"/>
    </gml:Edge>
    <gml:Edge gml:id="2466">
      <gml:directedNode orientation="-" xlink:href="#958"/>
      <gml:directedNode orientation="+" xlink:href="#985"/>
    </gml:Edge>
    <gml:Edge gml:id="2467">
      <gml:directedNode orientation="-" xlink:href="#984"/>
      <gml:directedNode orientation="+" xlink:href="#959"/>
    </gml:Edge>
    <gml:Edge gml:id="2468">
      <gml:directedNode orientation="-" xlink:href="#962"/>
      <gml:directedNode orientation="+" xlink:href="#989"/>
    </gml:Edge>
    <gml:Edge gml:id="2469">
      <gml:directedNode orientation="-" xlink:href="#988"/>
      <gml:directedNode orientation="+" xlink:href="#963"/>
    </gml:Edge>
    <gml:Edge gml:id="2470">
      <gml:directedNode orientation="-" xlink:href="#966"/>
      <gml:directedNode orientation="+" xlink:href="#993"/>
    </gml:Edge>
    <gml:Edge gml:id="2471">
      <gml:directedNode orientation="-" xlink:href="#992"/>
      <gml:directedNode orientation="+" xlink:href="#967"/>
    </gml:Edge>
    <gml:Edge gml:id="2472">
      <gml:directedNode orientation="-" xlink:href="#970"/>
      <gml:directedNode orientation="+" xlink:href="#997"/>
    </gml:Edge>
    <gml:Edge gml:id="2473">
      <gml:directedNode orientation="-" xlink:href="#996"/>
      <gml:directedNode orientation="+" xlink:href="#971"/>
    </gml:Edge>
    <gml:Edge gml:id="2474">
      <gml:directedNode orientation="-" xlink:href="#974"/>
      <gml:directedNode orientation="+" xlink:href="#1001"/>
    </gml:Edge>
    <gml:Edge gml:id="2475">
      <gml:directedNode orientation="-" xlink:href="#1000"/>
      <gml:directedNode orientation="+" xlink:href="#975"/>
    </gml:Edge>
    <gml:Edge gml:id="2476">
      <gml:directedNode orientation="-" xlink:href="#978"/>
      <gml:directedNode orientation="+" xlink:href="#1005"/>
    </gml:Edge>
    <gml:Edge gml:id="2477">
      <gml:directedNode orientation="-" xlink:href="#1004"/>
      <gml:directedNode orientation="+" xlink:href="#979"/>
    </gml:Edge>
    <gml:Edge gml:id="2478">
      <gml:directedNode orientation="-" xlink:href="#982"/>
      <gml:directedNode orientation="+" xlink:href="#1009"/>
    </gml:Edge>
    <gml:Edge gml:id="2479">
      <gml:directedNode orientation="-" xlink:href="#1008"/>
      <gml:directedNode orientation="+" xlink:href="#983"/>
    </gml:Edge>
    <gml:Edge gml:id="2480">
      <gml:directedNode orientation="-" xlink:href="#986"/>
      <gml:directedNode orientation="+" xlink:href="#1013"/>
    </gml:Edge>
    <gml:Edge gml:id="2481">
      <gml:directedNode orientation="-" xlink:href="#1012"/>
      <gml:directedNode orientation="+" xlink:href="#987"/>
    </gml:Edge>
    <gml:Edge gml:id="2482">
      <gml:directedNode orientation="-" xlink:href="#990"/>
      <gml:directedNode orientation="+" xlink:href="#1017"/>
    </gml:Edge>
    <gml:Edge gml:id="2483">
      <gml:directedNode orientation="-" xlink:href="#1016"/>
      <gml:directedNode orientation="+" xlink:href="#991"/>
    </gml:Edge>
    <gml:Edge gml:id="2484">
      <gml:directedNode orientation="-" xlink:href="#994"/>
      <gml:directedNode orientation="+" xlink:href="#1021"/>
    </gml:Edge>
    <gml:Edge gml:id="2485">
      <gml:directedNode orientation="-" xlink:href="#1020"/>
      <gml:directedNode orientation="+" xlink:href="#995"/>
    </gml:Edge>
    <gml:Edge gml:id="2486">
      <gml:directedNode orientation="-" xlink:href="#998"/>
      <gml:directedNode orientation="+" xlink:href="#1025"/>
    </gml:Edge>
    <gml:Edge gml:id="2487">
      <gml:directedNode orientation="-" xlink:href="#1024"/>
      <gml:directedNode orientation="+" xlink:href="#999"/>
    </gml:Edge>
    <gml:Edge gml:id="2488">
      <gml:directedNode orientation="-" xlink:href="#1002"/>
      <gml:directedNode orientation="+" xlink:href="#1029"/>
    </gml:Edge>
    <gml:Edge gml:id="2489">
      <gml:directedNode orientation="-" xlink:href="#1028"/>
      <gml:directedNode orientation="+" xlink:href="#1003"/>
    </gml:Edge>
    <gml:Edge gml:id="2490">
      <gml:directedNode orientation="-" xlink:href="#1006"/>
      <gml:directedNode orientation="+" xlink:href="#1033"/>
    </gml:Edge>
    <gml:Edge gml:id="2491">
      <gml:directedNode orientation="-" xlink:href="#1032"/>
      <gml:directedNode orientation="+" xlink:href="#1007"/>
    </gml:Edge>
    <gml:Edge gml:id="2492">
      <gml:directedNode orientation="-" xlink:href="#1010"/>
      <gml:directedNode orientation="+" xlink:href="#1037"/>
    </gml:Edge>
    <gml:Edge gml:id="2493">
      <gml:directedNode orientation="-" xlink:href="#1036"/>
      <gml:directedNode orientation="+" xlink:href="#1011"/>
    </gml:Edge>
    <gml:Edge gml:id="2494">
      <gml:directedNode orientation="-" xlink:href="#1014"/>
      <gml:directedNode orientation="+" xlink:href="#1041"/>
    </gml:Edge>
    <gml:Edge gml:id="2495">
      <gml:directedNode orientation="-" xlink:href="#1040"/>
      <gml:directedNode orientation="+" xlink:href="#1015"/>
    </gml:Edge>
    <gml:Edge gml:id="2496">
      <gml:directedNode orientation="-" xlink:href="#1018"/>
      <gml:directedNode orientation="+" xlink:href="#1045"/>
    </gml:Edge>
    <gml:Edge gml:id="2497">
      <gml:directedNode orientation="-" xlink:href="#1044"/>
      <gml:directedNode orientation="+" xlink:href="#1019"/>
    </gml:Edge>
    <gml:Edge gml:id="2498">
      <gml:directedNode orientation="-" xlink:href="#1022"/>
      <gml:directedNode orientation="+" xlink:href="#1049"/>
    </gml:Edge>
    <gml:Edge gml:id="2499">
      <gml:directedNode orientation="-" xlink:href="#1048"/>
      <gml:directedNode orientation="+" xlink:href="#1023"/>
    </gml:Edge>
    <gml:Edge gml:id="2500">
      <gml:directedNode orientation="-" xlink:href="#1026"/>
      <gml:directedNode orientation="+" xlink:href="#1053"/>
    </gml:Edge>
    <gml:Edge gml:id="2501">
      <gml:directedNode orientation="-" xlink:href="#1052"/>
      <gml:directedNode orientation="+" xlink:href="#1027"/>
    </gml:Edge>
    <gml:Edge gml:id="2502">
      <gml:directedNode orientation="-" xlink:href="#1030"/>
      <gml:directedNode orientation="+" xlink:href="#1057"/>
    </gml:Edge>
    <gml:Edge gml:id="2503">
      <gml:directedNode orientation="-" xlink:href="#1056"/>
      <gml:directedNode orientation="+" xlink:href="#1031"/>
    </gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="2745">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1060"/>
        <gml:directedEdge orientation="+" xlink:href="#1061" rcr:neighbour="2504"/>
        <gml:directedEdge orientation="+" xlink:href="#1062"/>
        <gml:directedEdge orientation="+" xlink:href="#1063"/>
        <gml:directedEdge orientation="+" xlink:href="#1064"/>
        <gml:directedEdge orientation="+" xlink:href="#1065"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2746">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1069"/>
        <gml:directedEdge orientation="+" xlink:href="#1070" rcr:neighbour="2505"/>
        <gml:directedEdge orientation="+" xlink:href="#1071"/>
        <gml:directedEdge orientation="+" xlink:href="#1072"/>
        <gml:directedEdge orientation="+" xlink:href="#1073"/>
        <gml:directedEdge orientation="+" xlink:href="#1074"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2747">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1078"/>
        <gml:directedEdge orientation="+" xlink:href="#1079"/>
        <gml:directedEdge orientation="+" xlink:href="#1080"/>
        <gml:directedEdge orientation="+" xlink:href="#1081" rcr:neighbour="2506"/>
        <gml:directedEdge orientation="+" xlink:href="#1082"/>
        <gml:directedEdge orientation="+" xlink:href="#1083"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2748">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1087"/>
        <gml:directedEdge orientation="+" xlink:href="#1088" rcr:neighbour="2507"/>
        <gml:directedEdge orientation="+" xlink:href="#1089"/>
        <gml:directedEdge orientation="+" xlink:href="#1090"/>
        <gml:directedEdge orientation="+" xlink:href="#1091"/>
        <gml:directedEdge orientation="+" xlink:href="#1092"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2749">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1096"/>
        <gml:directedEdge orientation="+" xlink:href="#1097" rcr:neighbour="2508"/>
        <gml:directedEdge orientation="+" xlink:href="#1098"/>
        <gml:directedEdge orientation="+" xlink:href="#1099"/>
        <gml:directedEdge orientation="+" xlink:href="#1100"/>
        <gml:directedEdge orientation="+" xlink:href="#1101"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2750">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1105"/>
        <gml:directedEdge orientation="+" xlink:href="#1106"/>
        <gml:directedEdge orientation="+" xlink:href="#1107"/>
        <gml:directedEdge orientation="+" xlink:href="#1108" rcr:neighbour="2509"/>
        <gml:directedEdge orientation="+" xlink:href="#1109"/>
        <gml:directedEdge orientation="+" xlink:href="#1110"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2751">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1114"/>
        <gml:directedEdge orientation="+" xlink:href="#1115" rcr:neighbour="2510"/>
        <gml:directedEdge orientation="+" xlink:href="#1116"/>
        <gml:directedEdge orientation="+" xlink:href="#1117"/>
        <gml:directedEdge orientation="+" xlink:href="#1118"/>
        <gml:directedEdge orientation="+" xlink:href="#1119"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2752">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1123"/>
        <gml:directedEdge orientation="+" xlink:href="#1124" rcr:neighbour="2511"/>
        <gml:directedEdge orientation="+" xlink:href="#1125"/>
        <gml:directedEdge orientation="+" xlink:href="#1126"/>
        <gml:directedEdge orientation="+" xlink:href="#1127"/>
        <gml:directedEdge orientation="+" xlink:href="#1128"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2753">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1132"/>
        <gml:directedEdge orientation="+" xlink:href="#1133"/>
        <gml:directedEdge orientation="+" xlink:href="#1134"/>
        <gml:directedEdge orientation="+" xlink:href="#1135" rcr:neighbour="2512"/>
        <gml:directedEdge orientation="+" xlink:href="#1136"/>
        <gml:directedEdge orientation="+" xlink:href="#1137"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2754">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1141"/>
        <gml:directedEdge orientation="+" xlink:href="#1142" rcr:neighbour="2513"/>
        <gml:directedEdge orientation="+" xlink:href="#1143"/>
        <gml:directedEdge orientation="+" xlink:href="#1144"/>
        <gml:directedEdge orientation="+" xlink:href="#1145"/>
        <gml:directedEdge orientation="+" xlink:href="#1146"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2755">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1150"/>
        <gml:directedEdge orientation="+" xlink:href="#1151" rcr:neighbour="2514"/>
        <gml:directedEdge orientation="+" xlink:href="#1152"/>
        <gml:directedEdge orientation="+" xlink:href="#1153"/>
        <gml:directedEdge orientation="+" xlink:href="#1154"/>
        <gml:directedEdge orientation="+" xlink:href="#1155"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2756">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1159"/>
        <gml:directedEdge orientation="+" xlink:href="#1160"/>
        <gml:directedEdge orientation="+" xlink:href="#1161"/>
        <gml:directedEdge orientation="+" xlink:href="#1162" rcr:neighbour="2515"/>
        <gml:directedEdge orientation="+" xlink:href="#1163"/>
        <gml:directedEdge orientation="+" xlink:href="#1164"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2757">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1168"/>
        <gml:directedEdge orientation="+" xlink:href="#1169" rcr:neighbour="2516"/>
        <gml:directedEdge orientation="+" xlink:href="#1170"/>
        <gml:directedEdge orientation="+" xlink:href="#1171"/>
        <gml:directedEdge orientation="+" xlink:href="#1172"/>
        <gml:directedEdge orientation="+" xlink:href="#1173"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2758">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1177"/>
        <gml:directedEdge orientation="+" xlink:href="#1178" rcr:neighbour="2517"/>
        <gml:directedEdge orientation="+" xlink:href="#1179"/>
        <gml:directedEdge orientation="+" xlink:href="#1180"/>
        <gml:directedEdge orientation="+" xlink:href="#1181"/>
        <gml:directedEdge orientation="+" xlink:href="#1182"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2759">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1186"/>
        <gml:directedEdge orientation="+" xlink:href="#1187"/>
        <gml:directedEdge orientation="+" xlink:href="#1188"/>
        <gml:directedEdge orientation="+" xlink:href="#1189" rcr:neighbour="2518"/>
        <gml:directedEdge orientation="+" xlink:href="#1190"/>
        <gml:directedEdge orientation="+" xlink:href="#1191"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2760">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1195"/>
        <gml:directedEdge orientation="+" xlink:href="#1196" rcr:neighbour="2519"/>
        <gml:directedEdge orientation="+" xlink:href="#1197"/>
        <gml:directedEdge orientation="+" xlink:href="#1198"/>
        <gml:directedEdge orientation="+" xlink:href="#1199"/>
        <gml:directedEdge orientation="+" xlink:href="#1200"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2761">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1204"/>
        <gml:directedEdge orientation="+" xlink:href="#1205" rcr:neighbour="2520"/>
        <gml:directedEdge orientation="+" xlink:href="#1206"/>
        <gml:directedEdge orientation="+" xlink:href="#1207"/>
        <gml:directedEdge orientation="+" xlink:href="#1208"/>
        <gml:directedEdge orientation="+" xlink:href="#1209"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2762">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1213"/>
        <gml:directedEdge orientation="+" xlink:href="#1214"/>
        <gml:directedEdge orientation="+" xlink:href="#1215"/>
        <gml:directedEdge orientation="+" xlink:href="#1216" rcr:neighbour="2521"/>
        <gml:directedEdge orientation="+" xlink:href="#1217"/>
        <gml:directedEdge orientation="+" xlink:href="#1218"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2763">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1222"/>
        <gml:directedEdge orientation="+" xlink:href="#1223" rcr:neighbour="2522"/>
        <gml:directedEdge orientation="+" xlink:href="#1224"/>
        <gml:directedEdge orientation="+" xlink:href="#1225"/>
        <gml:directedEdge orientation="+" xlink:href="#1226"/>
        <gml:directedEdge orientation="+" xlink:href="#1227"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2764">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1231"/>
        <gml:directedEdge orientation="+" xlink:href="#1232" rcr:neighbour="2523"/>
        <gml:directedEdge orientation="+" xlink:href="#1233"/>
        <gml:directedEdge orientation="+" xlink:href="#1234"/>
        <gml:directedEdge orientation="+" xlink:href="#1235"/>
        <gml:directedEdge orientation="+" xlink:href="#1236"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2765">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1240"/>
        <gml:directedEdge orientation="+" xlink:href="#1241"/>
        <gml:directedEdge orientation="+" xlink:href="#1242"/>
        <gml:directedEdge orientation="+" xlink:href="#1243" rcr:neighbour="2524"/>
        <gml:directedEdge orientation="+" xlink:href="#1244"/>
        <gml:directedEdge orientation="+" xlink:href="#1245"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2766">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1249"/>
        <gml:directedEdge orientation="+" xlink:href="#1250" rcr:neighbour="2525"/>
        <gml:directedEdge orientation="+" xlink:href="#1251"/>
        <gml:directedEdge orientation="+" xlink:href="#1252"/>
        <gml:directedEdge orientation="+" xlink:href="#1253"/>
        <gml:directedEdge orientation="+" xlink:href="#1254"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2767">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1258"/>
        <gml:directedEdge orientation="+" xlink:href="#1259" rcr:neighbour="2526"/>
        <gml:directedEdge orientation="+" xlink:href="#1260"/>
        <gml:directedEdge orientation="+" xlink:href="#1261"/>
        <gml:directedEdge orientation="+" xlink:href="#1262"/>
        <gml:directedEdge orientation="+" xlink:href="#1263"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2768">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1267"/>
        <gml:directedEdge orientation="+" xlink:href="#1268"/>
        <gml:directedEdge orientation="+" xlink:href="#1269"/>
        <gml:directedEdge orientation="+" xlink:href="#1270" rcr:neighbour="2527"/>
        <gml:directedEdge orientation="+" xlink:href="#1271"/>
        <gml:directedEdge orientation="+" xlink:href="#1272"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2769">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1276"/>
        <gml:directedEdge orientation="+" xlink:href="#1277" rcr:neighbour="2528"/>
        <gml:directedEdge orientation="+" xlink:href="#1278"/>
        <gml:directedEdge orientation="+" xlink:href="#1279"/>
        <gml:directedEdge orientation="+" xlink:href="#1280"/>
        <gml:directedEdge orientation="+" xlink:href="#1281"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2770">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1285"/>
        <gml:directedEdge orientation="+" xlink:href="#1286" rcr:neighbour="2529"/>
        <gml:directedEdge orientation="+" xlink:href="#1287"/>
        <gml:directedEdge orientation="+" xlink:href="#1288"/>
        <gml:directedEdge orientation="+" xlink:href="#1289"/>
        <gml:directedEdge orientation="+" xlink:href="#1290"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2771">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1294"/>
        <gml:directedEdge orientation="+" xlink:href="#1295"/>
        <gml:directedEdge orientation="+" xlink:href="#1296"/>
        <gml:directedEdge orientation="+" xlink:href="#1297" rcr:neighbour="2530"/>
        <gml:directedEdge orientation="+" xlink:href="#1298"/>
        <gml:directedEdge orientation="+" xlink:href="#1299"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2772">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1303"/>
        <gml:directedEdge orientation="+" xlink:href="#1304" rcr:neighbour="2531"/>
        <gml:directedEdge orientation="+" xlink:href="#1305"/>
        <gml:directedEdge orientation="+" xlink:href="#1306"/>
        <gml:directedEdge orientation="+" xlink:href="#1307"/>
        <gml:directedEdge orientation="+" xlink:href="#1308"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2773">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1312"/>
        <gml:directedEdge orientation="+" xlink:href="#1313" rcr:neighbour="2532"/>
        <gml:directedEdge orientation="+" xlink:href="#1314"/>
        <gml:directedEdge orientation="+" xlink:href="#1315"/>
        <gml:directedEdge orientation="+" xlink:href="#1316"/>
        <gml:directedEdge orientation="+" xlink:href="#1317"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2774">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1321"/>
        <gml:directedEdge orientation="+" xlink:href="#1322"/>
        <gml:directedEdge orientation="+" xlink:href="#1323"/>
        <gml:directedEdge orientation="+" xlink:href="#1324" rcr:neighbour="2533"/>
        <gml:directedEdge orientation="+" xlink:href="#1325"/>
        <gml:directedEdge orientation="+" xlink:href="#1326"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2775">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1330"/>
        <gml:directedEdge orientation="+" xlink:href="#1331" rcr:neighbour="2534"/>
        <gml:directedEdge orientation="+" xlink:href="#1332"/>
        <gml:directedEdge orientation="+" xlink:href="#1333"/>
        <gml:directedEdge orientation="+" xlink:href="#1334"/>
        <gml:directedEdge orientation="+" xlink:href="#1335"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2776">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1339"/>
        <gml:directedEdge orientation="+" xlink:href="#1340" rcr:neighbour="2535"/>
        <gml:directedEdge orientation="+" xlink:href="#1341"/>
        <gml:directedEdge orientation="+" xlink:href="#1342"/>
        <gml:directedEdge orientation="+" xlink:href="#1343"/>
        <gml:directedEdge orientation="+" xlink:href="#1344"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2777">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1348"/>
        <gml:directedEdge orientation="+" xlink:href="#1349"/>
        <gml:directedEdge orientation="+" xlink:href="#1350"/>
        <gml:directedEdge orientation="+" xlink:href="#1351" rcr:neighbour="2536"/>
        <gml:directedEdge orientation="+" xlink:href="#1352"/>
        <gml:directedEdge orientation="+" xlink:href="#1353"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2778">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1357"/>
        <gml:directedEdge orientation="+" xlink:href="#1358" rcr:neighbour="2537"/>
        <gml:directedEdge orientation="+" xlink:href="#1359"/>
        <gml:directedEdge orientation="+" xlink:href="#1360"/>
        <gml:directedEdge orientation="+" xlink:href="#1361"/>
        <gml:directedEdge orientation="+" xlink:href="#1362"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2779">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1366"/>
        <gml:directedEdge orientation="+" xlink:href="#1367" rcr:neighbour="2538"/>
        <gml:directedEdge orientation="+" xlink:href="#1368"/>
        <gml:directedEdge orientation="+" xlink:href="#1369"/>
        <gml:directedEdge orientation="+" xlink:href="#1370"/>
        <gml:directedEdge orientation="+" xlink:href="#1371"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2780">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1375"/>
        <gml:directedEdge orientation="+" xlink:href="#1376"/>
        <gml:directedEdge orientation="+" xlink:href="#1377"/>
        <gml:directedEdge orientation="+" xlink:href="#1378" rcr:neighbour="2539"/>
        <gml:directedEdge orientation="+" xlink:href="#1379"/>
        <gml:directedEdge orientation="+" xlink:href="#1380"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2781">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1384"/>
        <gml:directedEdge orientation="+" xlink:href="#1385" rcr:neighbour="2540"/>
        <gml:directedEdge orientation="+" xlink:href="#1386"/>
        <gml:directedEdge orientation="+" xlink:href="#1387"/>
        <gml:directedEdge orientation="+" xlink:href="#1388"/>
        <gml:directedEdge orientation="+" xlink:href="#1389"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2782">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1393"/>
        <gml:directedEdge orientation="+" xlink:href="#1394" rcr:neighbour="2541"/>
        <gml:directedEdge orientation="+" xlink:href="#1395"/>
        <gml:directedEdge orientation="+" xlink:href="#1396"/>
        <gml:directedEdge orientation="+" xlink:href="#1397"/>
        <gml:directedEdge orientation="+" xlink:href="#1398"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2783">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1402"/>
        <gml:directedEdge orientation="+" xlink:href="#1403"/>
        <gml:directedEdge orientation="+" xlink:href="#1404"/>
        <gml:directedEdge orientation="+" xlink:href="#1405" rcr:neighbour="2542"/>
        <gml:directedEdge orientation="+" xlink:href="#1406"/>
        <gml:directedEdge orientation="+" xlink:href="#1407"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2784">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1411"/>
        <gml:directedEdge orientation="+" xlink:href="#1412" rcr:neighbour="2543"/>
        <gml:directedEdge orientation="+" xlink:href="#1413"/>
        <gml:directedEdge orientation="+" xlink:href="#1414"/>
        <gml:directedEdge orientation="+" xlink:href="#1415"/>
        <gml:directedEdge orientation="+" xlink:href="#1416"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2785">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1420"/>
        <gml:directedEdge orientation="+" xlink:href="#1421" rcr:neighbour="2544"/>
        <gml:directedEdge orientation="+" xlink:href="#1422"/>
        <gml:directedEdge orientation="+" xlink:href="#1423"/>
        <gml:directedEdge orientation="+" xlink:href="#1424"/>
        <gml:directedEdge orientation="+" xlink:href="#1425"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2786">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1429"/>
        <gml:directedEdge orientation="+" xlink:href="#1430"/>
        <gml:directedEdge orientation="+" xlink:href="#1431"/>
        <gml:directedEdge orientation="+" xlink:href="#1432" rcr:neighbour="2545"/>
        <gml:directedEdge orientation="+" xlink:href="#1433"/>
        <gml:directedEdge orientation="+" xlink:href="#1434"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2787">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1438"/>
        <gml:directedEdge orientation="+" xlink:href="#1439" rcr:neighbour="2546"/>
        <gml:directedEdge orientation="+" xlink:href="#1440"/>
        <gml:directedEdge orientation="+" xlink:href="#1441"/>
        <gml:directedEdge orientation="+" xlink:href="#1442"/>
        <gml:directedEdge orientation="+" xlink:href="#1443"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2788">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1447"/>
        <gml:directedEdge orientation="+" xlink:href="#1448" rcr:neighbour="2547"/>
        <gml:directedEdge orientation="+" xlink:href="#1449"/>
        <gml:directedEdge orientation="+" xlink:href="#1450"/>
        <gml:directedEdge orientation="+" xlink:href="#1451"/>
        <gml:directedEdge orientation="+" xlink:href="#1452"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2789">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1456"/>
        <gml:directedEdge orientation="+" xlink:href="#1457"/>
        <gml:directedEdge orientation="+" xlink:href="#1458"/>
        <gml:directedEdge orientation="+" xlink:href="#1459" rcr:neighbour="2548"/>
        <gml:directedEdge orientation="+" xlink:href="#1460"/>
        <gml:directedEdge orientation="+" xlink:href="#1461"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2790">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1465"/>
        <gml:directedEdge orientation="+" xlink:href="#1466" rcr:neighbour="2549"/>
        <gml:directedEdge orientation="+" xlink:href="#1467"/>
        <gml:directedEdge orientation="+" xlink:href="#1468"/>
        <gml:directedEdge orientation="+" xlink:href="#1469"/>
        <gml:directedEdge orientation="+" xlink:href="#1470"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2791">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1474"/>
        <gml:directedEdge orientation="+" xlink:href="#1475" rcr:neighbour="2550"/>
        <gml:directedEdge orientation="+" xlink:href="#1476"/>
        <gml:directedEdge orientation="+" xlink:href="#1477"/>
        <gml:directedEdge orientation="+" xlink:href="#1478"/>
        <gml:directedEdge orientation="+" xlink:href="#1479"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2792">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1483"/>
        <gml:directedEdge orientation="+" xlink:href="#1484"/>
        <gml:directedEdge orientation="+" xlink:href="#1485"/>
        <gml:directedEdge orientation="+" xlink:href="#1486" rcr:neighbour="2551"/>
        <gml:directedEdge orientation="+" xlink:href="#1487"/>
        <gml:directedEdge orientation="+" xlink:href="#1488"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2793">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1492"/>
        <gml:directedEdge orientation="+" xlink:href="#1493" rcr:neighbour="2552"/>
        <gml:directedEdge orientation="+" xlink:href="#1494"/>
        <gml:directedEdge orientation="+" xlink:href="#1495"/>
        <gml:directedEdge orientation="+" xlink:href="#1496"/>
        <gml:directedEdge orientation="+" xlink:href="#1497"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2794">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1501"/>
        <gml:directedEdge orientation="+" xlink:href="#1502" rcr:neighbour="2553"/>
        <gml:directedEdge orientation="+" xlink:href="#1503"/>
        <gml:directedEdge orientation="+" xlink:href="#1504"/>
        <gml:directedEdge orientation="+" xlink:href="#1505"/>
        <gml:directedEdge orientation="+" xlink:href="#1506"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2795">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1510"/>
        <gml:directedEdge orientation="+" xlink:href="#1511"/>
        <gml:directedEdge orientation="+" xlink:href="#1512"/>
        <gml:directedEdge orientation="+" xlink:href="#1513" rcr:neighbour="2554"/>
        <gml:directedEdge orientation="+" xlink:href="#1514"/>
        <gml:directedEdge orientation="+" xlink:href="#1515"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2796">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1519"/>
        <gml:directedEdge orientation="+" xlink:href="#1520" rcr:neighbour="2555"/>
        <gml:directedEdge orientation="+" xlink:href="#1521"/>
        <gml:directedEdge orientation="+" xlink:href="#1522"/>
        <gml:directedEdge orientation="+" xlink:href="#1523"/>
        <gml:directedEdge orientation="+" xlink:href="#1524"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2797">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1528"/>
        <gml:directedEdge orientation="+" xlink:href="#1529" rcr:neighbour="2556"/>
        <gml:directedEdge orientation="+" xlink:href="#1530"/>
        <gml:directedEdge orientation="+" xlink:href="#1531"/>
        <gml:directedEdge orientation="+" xlink:href="#1532"/>
        <gml:directedEdge orientation="+" xlink:href="#1533"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2798">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1537"/>
        <gml:directedEdge orientation="+" xlink:href="#1538"/>
        <gml:directedEdge orientation="+" xlink:href="#1539"/>
        <gml:directedEdge orientation="+" xlink:href="#1540" rcr:neighbour="2557"/>
        <gml:directedEdge orientation="+" xlink:href="#1541"/>
        <gml:directedEdge orientation="+" xlink:href="#1542"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2799">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1546"/>
        <gml:directedEdge orientation="+" xlink:href="#1547" rcr:neighbour="2558"/>
        <gml:directedEdge orientation="+" xlink:href="#1548"/>
        <gml:directedEdge orientation="+" xlink:href="#1549"/>
        <gml:directedEdge orientation="+" xlink:href="#1550"/>
        <gml:directedEdge orientation="+" xlink:href="#1551"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2800">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1555"/>
        <gml:directedEdge orientation="+" xlink:href="#1556" rcr:neighbour="2559"/>
        <gml:directedEdge orientation="+" xlink:href="#1557"/>
        <gml:directedEdge orientation="+" xlink:href="#1558"/>
        <gml:directedEdge orientation="+" xlink:href="#1559"/>
        <gml:directedEdge orientation="+" xlink:href="#1560"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2801">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1564"/>
        <gml:directedEdge orientation="+" xlink:href="#1565"/>
        <gml:directedEdge orientation="+" xlink:href="#1566"/>
        <gml:directedEdge orientation="+" xlink:href="#1567" rcr:neighbour="2560"/>
        <gml:directedEdge orientation="+" xlink:href="#1568"/>
        <gml:directedEdge orientation="+" xlink:href="#1569"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2802">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1573"/>
        <gml:directedEdge orientation="+" xlink:href="#1574" rcr:neighbour="2561"/>
        <gml:directedEdge orientation="+" xlink:href="#1575"/>
        <gml:directedEdge orientation="+" xlink:href="#1576"/>
        <gml:directedEdge orientation="+" xlink:href="#1577"/>
        <gml:directedEdge orientation="+" xlink:href="#1578"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2803">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1582"/>
        <gml:directedEdge orientation="+" xlink:href="#1583" rcr:neighbour="2562"/>
        <gml:directedEdge orientation="+" xlink:href="#1584"/>
        <gml:directedEdge orientation="+" xlink:href="#1585"/>
        <gml:directedEdge orientation="+" xlink:href="#1586"/>
        <gml:directedEdge orientation="+" xlink:href="#1587"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2804">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1591"/>
        <gml:directedEdge orientation="+" xlink:href="#1592"/>
        <gml:directedEdge orientation="+" xlink:href="#1593"/>
        <gml:directedEdge orientation="+" xlink:href="#1594" rcr:neighbour="2563"/>
        <gml:directedEdge orientation="+" xlink:href="#1595"/>
        <gml:directedEdge orientation="+" xlink:href="#1596"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2805">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1600"/>
        <gml:directedEdge orientation="+" xlink:href="#1601" rcr:neighbour="2564"/>
        <gml:directedEdge orientation="+" xlink:href="#1602"/>
        <gml:directedEdge orientation="+" xlink:href="#1603"/>
        <gml:directedEdge orientation="+" xlink:href="#1604"/>
        <gml:directedEdge orientation="+" xlink:href="#1605"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2806">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1609"/>
        <gml:directedEdge orientation="+" xlink:href="#1610" rcr:neighbour="2565"/>
        <gml:directedEdge orientation="+" xlink:href="#1611"/>
        <gml:directedEdge orientation="+" xlink:href="#1612"/>
        <gml:directedEdge orientation="+" xlink:href="#1613"/>
        <gml:directedEdge orientation="+" xlink:href="#1614"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2807">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1618"/>
        <gml:directedEdge orientation="+" xlink:href="#1619"/>
        <gml:directedEdge orientation="+" xlink:href="#1620"/>
        <gml:directedEdge orientation="+" xlink:href="#1621" rcr:neighbour="2566"/>
        <gml:directedEdge orientation="+" xlink:href="#1622"/>
        <gml:directedEdge orientation="+" xlink:href="#1623"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2808">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1627"/>
        <gml:directedEdge orientation="+" xlink:href="#1628" rcr:neighbour="2567"/>
        <gml:directedEdge orientation="+" xlink:href="#1629"/>
        <gml:directedEdge orientation="+" xlink:href="#1630"/>
        <gml:directedEdge orientation="+" xlink:href="#1631"/>
        <gml:directedEdge orientation="+" xlink:href="#1632"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2809">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1636"/>
        <gml:directedEdge orientation="+" xlink:href="#1637" rcr:neighbour="2568"/>
        <gml:directedEdge orientation="+" xlink:href="#1638"/>
        <gml:directedEdge orientation="+" xlink:href="#1639"/>
        <gml:directedEdge orientation="+" xlink:href="#1640"/>
        <gml:directedEdge orientation="+" xlink:href="#1641"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2810">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1645"/>
        <gml:directedEdge orientation="+" xlink:href="#1646"/>
        <gml:directedEdge orientation="+" xlink:href="#1647"/>
        <gml:directedEdge orientation="+" xlink:href="#1648" rcr:neighbour="2569"/>
        <gml:directedEdge orientation="+" xlink:href="#1649"/>
        <gml:directedEdge orientation="+" xlink:href="#1650"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2811">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1654"/>
        <gml:directedEdge orientation="+" xlink:href="#1655" rcr:neighbour="2570"/>
        <gml:directedEdge orientation="+" xlink:href="#1656"/>
        <gml:directedEdge orientation="+" xlink:href="#1657"/>
        <gml:directedEdge orientation="+" xlink:href="#1658"/>
        <gml:directedEdge orientation="+" xlink:href="#1659"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2812">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1663"/>
        <gml:directedEdge orientation="+" xlink:href="#1664" rcr:neighbour="2571"/>
        <gml:directedEdge orientation="+" xlink:href="#1665"/>
        <gml:directedEdge orientation="+" xlink:href="#1666"/>
        <gml:directedEdge orientation="+" xlink:href="#1667"/>
        <gml:directedEdge orientation="+" xlink:href="#1668"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2813">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1672"/>
        <gml:directedEdge orientation="+" xlink:href="#1673"/>
        <gml:directedEdge orientation="+" xlink:href="#1674"/>
        <gml:directedEdge orientation="+" xlink:href="#1675" rcr:neighbour="2572"/>
        <gml:directedEdge orientation="+" xlink:href="#1676"/>
        <gml:directedEdge orientation="+" xlink:href="#1677"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2814">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1681"/>
        <gml:directedEdge orientation="+" xlink:href="#1682" rcr:neighbour="2573"/>
        <gml:directedEdge orientation="+" xlink:href="#1683"/>
        <gml:directedEdge orientation="+" xlink:href="#1684"/>
        <gml:directedEdge orientation="+" xlink:href="#1685"/>
        <gml:directedEdge orientation="+" xlink:href="#1686"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2815">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1690"/>
        <gml:directedEdge orientation="+" xlink:href="#1691" rcr:neighbour="2574"/>
        <gml:directedEdge orientation="+" xlink:href="#1692"/>
        <gml:directedEdge orientation="+" xlink:href="#1693"/>
        <gml:directedEdge orientation="+" xlink:href="#1694"/>
        <gml:directedEdge orientation="+" xlink:href="#1695"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2816">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1699"/>
        <gml:directedEdge orientation="+" xlink:href="#1700"/>
        <gml:directedEdge orientation="+" xlink:href="#1701"/>
        <gml:directedEdge orientation="+" xlink:href="#1702" rcr:neighbour="2575"/>
        <gml:directedEdge orientation="+" xlink:href="#1703"/>
        <gml:directedEdge orientation="+" xlink:href="#1704"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2817">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1708"/>
        <gml:directedEdge orientation="+" xlink:href="#1709" rcr:neighbour="2576"/>
        <gml:directedEdge orientation="+" xlink:href="#1710"/>
        <gml:directedEdge orientation="+" xlink:href="#1711"/>
        <gml:directedEdge orientation="+" xlink:href="#1712"/>
        <gml:directedEdge orientation="+" xlink:href="#1713"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2818">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1717"/>
        <gml:directedEdge orientation="+" xlink:href="#1718" rcr:neighbour="2577"/>
        <gml:directedEdge orientation="+" xlink:href="#1719"/>
        <gml:directedEdge orientation="+" xlink:href="#1720"/>
        <gml:directedEdge orientation="+" xlink:href="#1721"/>
        <gml:directedEdge orientation="+" xlink:href="#1722"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2819">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1726"/>
        <gml:directedEdge orientation="+" xlink:href="#1727"/>
        <gml:directedEdge orientation="+" xlink:href="#1728"/>
        <gml:directedEdge orientation="+" xlink:href="#1729" rcr:neighbour="2578"/>
        <gml:directedEdge orientation="+" xlink:href="#1730"/>
        <gml:directedEdge orientation="+" xlink:href="#1731"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2820">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1735"/>
        <gml:directedEdge orientation="+" xlink:href="#1736" rcr:neighbour="2579"/>
        <gml:directedEdge orientation="+" xlink:href="#1737"/>
        <gml:directedEdge orientation="+" xlink:href="#1738"/>
        <gml:directedEdge orientation="+" xlink:href="#1739"/>
        <gml:directedEdge orientation="+" xlink:href="#1740"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2821">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1744"/>
        <gml:directedEdge orientation="+" xlink:href="#1745" rcr:neighbour="2580"/>
        <gml:directedEdge orientation="+" xlink:href="#1746"/>
        <gml:directedEdge orientation="+" xlink:href="#1747"/>
        <gml:directedEdge orientation="+" xlink:href="#1748"/>
        <gml:directedEdge orientation="+" xlink:href="#1749"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2822">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1753"/>
        <gml:directedEdge orientation="+" xlink:href="#1754"/>
        <gml:directedEdge orientation="+" xlink:href="#1755"/>
        <gml:directedEdge orientation="+" xlink:href="#1756" rcr:neighbour="2581"/>
        <gml:directedEdge orientation="+" xlink:href="#1757"/>
        <gml:directedEdge orientation="+" xlink:href="#1758"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2823">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1762"/>
        <gml:directedEdge orientation="+" xlink:href="#1763" rcr:neighbour="2582"/>
        <gml:directedEdge orientation="+" xlink:href="#1764"/>
        <gml:directedEdge orientation="+" xlink:href="#1765"/>
        <gml:directedEdge orientation="+" xlink:href="#1766"/>
        <gml:directedEdge orientation="+" xlink:href="#1767"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2824">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1771"/>
        <gml:directedEdge orientation="+" xlink:href="#1772" rcr:neighbour="2583"/>
        <gml:directedEdge orientation="+" xlink:href="#1773"/>
        <gml:directedEdge orientation="+" xlink:href="#1774"/>
        <gml:directedEdge orientation="+" xlink:href="#1775"/>
        <gml:directedEdge orientation="+" xlink:href="#1776"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2825">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1780"/>
        <gml:directedEdge orientation="+" xlink:href="#1781"/>
        <gml:directedEdge orientation="+" xlink:href="#1782"/>
        <gml:directedEdge orientation="+" xlink:href="#1783" rcr:neighbour="2584"/>
        <gml:directedEdge orientation="+" xlink:href="#1784"/>
        <gml:directedEdge orientation="+" xlink:href="#1785"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2826">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1789"/>
        <gml:directedEdge orientation="+" xlink:href="#1790" rcr:neighbour="2585"/>
        <gml:directedEdge orientation="+" xlink:href="#1791"/>
        <gml:directedEdge orientation="+" xlink:href="#1792"/>
        <gml:directedEdge orientation="+" xlink:href="#1793"/>
        <gml:directedEdge orientation="+" xlink:href="#1794"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2827">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1798"/>
        <gml:directedEdge orientation="+" xlink:href="#1799" rcr:neighbour="2586"/>
        <gml:directedEdge orientation="+" xlink:href="#1800"/>
        <gml:directedEdge orientation="+" xlink:href="#1801"/>
        <gml:directedEdge orientation="+" xlink:href="#1802"/>
        <gml:directedEdge orientation="+" xlink:href="#1803"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2828">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1807"/>
        <gml:directedEdge orientation="+" xlink:href="#1808"/>
        <gml:directedEdge orientation="+" xlink:href="#1809"/>
        <gml:directedEdge orientation="+" xlink:href="#1810" rcr:neighbour="2587"/>
        <gml:directedEdge orientation="+" xlink:href="#1811"/>
        <gml:directedEdge orientation="+" xlink:href="#1812"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2829">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1816"/>
        <gml:directedEdge orientation="+" xlink:href="#1817" rcr:neighbour="2588"/>
        <gml:directedEdge orientation="+" xlink:href="#1818"/>
        <gml:directedEdge orientation="+" xlink:href="#1819"/>
        <gml:directedEdge orientation="+" xlink:href="#1820"/>
        <gml:directedEdge orientation="+" xlink:href="#1821"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2830">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1825"/>
        <gml:directedEdge orientation="+" xlink:href="#1826" rcr:neighbour="2589"/>
        <gml:directedEdge orientation="+" xlink:href="#1827"/>
        <gml:directedEdge orientation="+" xlink:href="#1828"/>
        <gml:directedEdge orientation="+" xlink:href="#1829"/>
        <gml:directedEdge orientation="+" xlink:href="#1830"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2831">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1834"/>
        <gml:directedEdge orientation="+" xlink:href="#1835"/>
        <gml:directedEdge orientation="+" xlink:href="#1836"/>
        <gml:directedEdge orientation="+" xlink:href="#1837" rcr:neighbour="2590"/>
        <gml:directedEdge orientation="+" xlink:href="#1838"/>
        <gml:directedEdge orientation="+" xlink:href="#1839"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2832">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1843"/>
        <gml:directedEdge orientation="+" xlink:href="#1844" rcr:neighbour="2591"/>
        <gml:directedEdge orientation="+" xlink:href="#1845"/>
        <gml:directedEdge orientation="+" xlink:href="#1846"/>
        <gml:directedEdge orientation="+" xlink:href="#1847"/>
        <gml:directedEdge orientation="+" xlink:href="#1848"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2833">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1852"/>
        <gml:directedEdge orientation="+" xlink:href="#1853" rcr:neighbour="2592"/>
        <gml:directedEdge orientation="+" xlink:href="#1854"/>
        <gml:directedEdge orientation="+" xlink:href="#1855"/>
        <gml:directedEdge orientation="+" xlink:href="#1856"/>
        <gml:directedEdge orientation="+" xlink:href="#1857"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2834">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1861"/>
        <gml:directedEdge orientation="+" xlink:href="#1862"/>
        <gml:directedEdge orientation="+" xlink:href="#1863"/>
        <gml:directedEdge orientation="+" xlink:href="#1864" rcr:neighbour="2593"/>
        <gml:directedEdge orientation="+" xlink:href="#1865"/>
        <gml:directedEdge orientation="+" xlink:href="#1866"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2835">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1870"/>
        <gml:directedEdge orientation="+" xlink:href="#1871" rcr:neighbour="2594"/>
        <gml:directedEdge orientation="+" xlink:href="#1872"/>
        <gml:directedEdge orientation="+" xlink:href="#1873"/>
        <gml:directedEdge orientation="+" xlink:href="#1874"/>
        <gml:directedEdge orientation="+" xlink:href="#1875"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2836">
      <gml:Face rcr:floors="1" rcr:buildingcode="2" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1879"/>
        <gml:directedEdge orientation="+" xlink:href="#1880" rcr:neighbour="2595"/>
        <gml:directedEdge orientation="+" xlink:href="#1881"/>
        <gml:directedEdge orientation="+" xlink:href="#1882"/>
        <gml:directedEdge orientation="+" xlink:href="#1883"/>
        <gml:directedEdge orientation="+" xlink:href="#1884"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2837">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1888"/>
        <gml:directedEdge orientation="+" xlink:href="#1889"/>
        <gml:directedEdge orientation="+" xlink:href="#1890"/>
        <gml:directedEdge orientation="+" xlink:href="#1891" rcr:neighbour="2596"/>
        <gml:directedEdge orientation="+" xlink:href="#1892"/>
        <gml:directedEdge orientation="+" xlink:href="#1893"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2838">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1897"/>
        <gml:directedEdge orientation="+" xlink:href="#1898" rcr:neighbour="2597"/>
        <gml:directedEdge orientation="+" xlink:href="#1899"/>
        <gml:directedEdge orientation="+" xlink:href="#1900"/>
        <gml:directedEdge orientation="+" xlink:href="#1901"/>
        <gml:directedEdge orientation="+" xlink:href="#1902"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2839">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1906"/>
        <gml:directedEdge orientation="+" xlink:href="#1907" rcr:neighbour="2598"/>
        <gml:directedEdge orientation="+" xlink:href="#1908"/>
        <gml:directedEdge orientation="+" xlink:href="#1909"/>
        <gml:directedEdge orientation="+" xlink:href="#1910"/>
        <gml:directedEdge orientation="+" xlink:href="#1911"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2840">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1915"/>
        <gml:directedEdge orientation="+" xlink:href="#1916"/>
        <gml:directedEdge orientation="+" xlink:href="#1917"/>
        <gml:directedEdge orientation="+" xlink:href="#1918" rcr:neighbour="2599"/>
        <gml:directedEdge orientation="+" xlink:href="#1919"/>
        <gml:directedEdge orientation="+" xlink:href="#1920"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2841">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1924"/>
        <gml:directedEdge orientation="+" xlink:href="#1925" rcr:neighbour="2600"/>
        <gml:directedEdge orientation="+" xlink:href="#1926"/>
        <gml:directedEdge orientation="+" xlink:href="#1927"/>
        <gml:directedEdge orientation="+" xlink:href="#1928"/>
        <gml:directedEdge orientation="+" xlink:href="#1929"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2842">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1933"/>
        <gml:directedEdge orientation="+" xlink:href="#1934" rcr:neighbour="2601"/>
        <gml:directedEdge orientation="+" xlink:href="#1935"/>
        <gml:directedEdge orientation="+" xlink:href="#1936"/>
        <gml:directedEdge orientation="+" xlink:href="#1937"/>
        <gml:directedEdge orientation="+" xlink:href="#1938"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2843">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1942"/>
        <gml:directedEdge orientation="+" xlink:href="#1943"/>
        <gml:directedEdge orientation="+" xlink:href="#1944"/>
        <gml:directedEdge orientation="+" xlink:href="#1945" rcr:neighbour="2602"/>
        <gml:directedEdge orientation="+" xlink:href="#1946"/>
        <gml:directedEdge orientation="+" xlink:href="#1947"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2844">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1951"/>
        <gml:directedEdge orientation="+" xlink:href="#1952" rcr:neighbour="2603"/>
        <gml:directedEdge orientation="+" xlink:href="#1953"/>
        <gml:directedEdge orientation="+" xlink:href="#1954"/>
        <gml:directedEdge orientation="+" xlink:href="#1955"/>
        <gml:directedEdge orientation="+" xlink:href="#1956"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2845">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1960"/>
        <gml:directedEdge orientation="+" xlink:href="#1961" rcr:neighbour="2604"/>
        <gml:directedEdge orientation="+" xlink:href="#1962"/>
        <gml:directedEdge orientation="+" xlink:href="#1963"/>
        <gml:directedEdge orientation="+" xlink:href="#1964"/>
        <gml:directedEdge orientation="+" xlink:href="#1965"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2846">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1969"/>
        <gml:directedEdge orientation="+" xlink:href="#1970"/>
        <gml:directedEdge orientation="+" xlink:href="#1971"/>
        <gml:directedEdge orientation="+" xlink:href="#1972" rcr:neighbour="2605"/>
        <gml:directedEdge orientation="+" xlink:href="#1973"/>
        <gml:directedEdge orientation="+" xlink:href="#1974"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2847">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1978"/>
        <gml:directedEdge orientation="+" xlink:href="#1979" rcr:neighbour="2606"/>
        <gml:directedEdge orientation="+" xlink:href="#1980"/>
        <gml:directedEdge orientation="+" xlink:href="#1981"/>
        <gml:directedEdge orientation="+" xlink:href="#1982"/>
        <gml:directedEdge orientation="+" xlink:href="#1983"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2848">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1987"/>
        <gml:directedEdge orientation="+" xlink:href="#1988" rcr:neighbour="2607"/>
        <gml:directedEdge orientation="+" xlink:href="#1989"/>
        <gml:directedEdge orientation="+" xlink:href="#1990"/>
        <gml:directedEdge orientation="+" xlink:href="#1991"/>
        <gml:directedEdge orientation="+" xlink:href="#1992"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2849">
      <gml:Face rcr:floors="1" rcr:buildingcode="1" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1996"/>
        <gml:directedEdge orientation="+" xlink:href="#1997"/>
        <gml:directedEdge orientation="+" xlink:href="#1998"/>
        <gml:directedEdge orientation="+" xlink:href="#1999" rcr:neighbour="2608"/>
        <gml:directedEdge orientation="+" xlink:href="#2000"/>
        <gml:directedEdge orientation="+" xlink:href="#2001"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2850">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#2005"/>
        <gml:directedEdge orientation="+" xlink:href="#2006" rcr:neighbour="2609"/>
        <gml:directedEdge orientation="+" xlink:href="#2007"/>
        <gml:directedEdge orientation="+" xlink:href="#2008"/>
        <gml:directedEdge orientation="+" xlink:href="#2009"/>
        <gml:directedEdge orientation="+" xlink:href="#2010"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2851">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#2014"/>
        <gml:directedEdge orientation="+" xlink:href="#2015" rcr:neighbour="2610"/>
        <gml:directedEdge orientation="+" xlink:href="#2016"/>
        <gml:directedEdge orientation="+" xlink:href="#2017"/>
        <gml:directedEdge orientation="+" xlink:href="#2018"/>
        <gml:directedEdge orientation="+" xlink:href="#2019"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="2852">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#2023"/>
        <gml:directedEdge orientation="+" xlink:href="#2024"/>
        <gml:directedEdge orientation="+" xlink:href="#2025"/>
        <gml:directedEdge orientation="+" xlink:href="#2026" rcr:neighbour="2611"/>
        <gml:directedEdge orientation="+" xlink:href="#2027"/>
        <gml:directedEdge orientation="+" xlink:href="#2028"/>
      </gml:Face>
    </rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist>
    <rcr:road gml:id="2504">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1066" rcr:neighbour="2661"/>
        <gml:directedEdge orientation="+" xlink:href="#1067"/>
        <gml:directedEdge orientation="-" xlink:href="#1061" rcr:neighbour="2745"/>
        <gml:directedEdge orientation="+" xlink:href="#1068"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2505">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1075" rcr:neighbour="2661"/>
        <gml:directedEdge orientation="+" xlink:href="#1076"/>
        <gml:directedEdge orientation="-" xlink:href="#1070" rcr:neighbour="2746"/>
        <gml:directedEdge orientation="+" xlink:href="#1077"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2506">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1081" rcr:neighbour="2747"/>
        <gml:directedEdge orientation="+" xlink:href="#1084"/>
        <gml:directedEdge orientation="+" xlink:href="#1085" rcr:neighbour="2667"/>
        <gml:directedEdge orientation="+" xlink:href="#1086"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2507">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1093" rcr:neighbour="2662"/>
        <gml:directedEdge orientation="+" xlink:href="#1094"/>
        <gml:directedEdge orientation="-" xlink:href="#1088" rcr:neighbour="2748"/>
        <gml:directedEdge orientation="+" xlink:href="#1095"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2508">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1102" rcr:neighbour="2662"/>
        <gml:directedEdge orientation="+" xlink:href="#1103"/>
        <gml:directedEdge orientation="-" xlink:href="#1097" rcr:neighbour="2749"/>
        <gml:directedEdge orientation="+" xlink:href="#1104"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2509">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1108" rcr:neighbour="2750"/>
        <gml:directedEdge orientation="+" xlink:href="#1111"/>
        <gml:directedEdge orientation="+" xlink:href="#1112" rcr:neighbour="2668"/>
        <gml:directedEdge orientation="+" xlink:href="#1113"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2510">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1120" rcr:neighbour="2663"/>
        <gml:directedEdge orientation="+" xlink:href="#1121"/>
        <gml:directedEdge orientation="-" xlink:href="#1115" rcr:neighbour="2751"/>
        <gml:directedEdge orientation="+" xlink:href="#1122"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2511">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1129" rcr:neighbour="2663"/>
        <gml:directedEdge orientation="+" xlink:href="#1130"/>
        <gml:directedEdge orientation="-" xlink:href="#1124" rcr:neighbour="2752"/>
        <gml:directedEdge orientation="+" xlink:href="#1131"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2512">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1135" rcr:neighbour="2753"/>
        <gml:directedEdge orientation="+" xlink:href="#1138"/>
        <gml:directedEdge orientation="+" xlink:href="#1139" rcr:neighbour="2669"/>
        <gml:directedEdge orientation="+" xlink:href="#1140"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2513">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1147" rcr:neighbour="2664"/>
        <gml:directedEdge orientation="+" xlink:href="#1148"/>
        <gml:directedEdge orientation="-" xlink:href="#1142" rcr:neighbour="2754"/>
        <gml:directedEdge orientation="+" xlink:href="#1149"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2514">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1156" rcr:neighbour="2664"/>
        <gml:directedEdge orientation="+" xlink:href="#1157"/>
        <gml:directedEdge orientation="-" xlink:href="#1151" rcr:neighbour="2755"/>
        <gml:directedEdge orientation="+" xlink:href="#1158"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2515">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1162" rcr:neighbour="2756"/>
        <gml:directedEdge orientation="+" xlink:href="#1165"/>
        <gml:directedEdge orientation="+" xlink:href="#1166" rcr:neighbour="2670"/>
        <gml:directedEdge orientation="+" xlink:href="#1167"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2516">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1174" rcr:neighbour="2665"/>
        <gml:directedEdge orientation="+" xlink:href="#1175"/>
        <gml:directedEdge orientation="-" xlink:href="#1169" rcr:neighbour="2757"/>
        <gml:directedEdge orientation="+" xlink:href="#1176"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2517">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1183" rcr:neighbour="2665"/>
        <gml:directedEdge orientation="+" xlink:href="#1184"/>
        <gml:directedEdge orientation="-" xlink:href="#1178" rcr:neighbour="2758"/>
        <gml:directedEdge orientation="+" xlink:href="#1185"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2518">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1189" rcr:neighbour="2759"/>
        <gml:directedEdge orientation="+" xlink:href="#1192"/>
        <gml:directedEdge orientation="+" xlink:href="#1193" rcr:neighbour="2671"/>
        <gml:directedEdge orientation="+" xlink:href="#1194"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2519">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1201" rcr:neighbour="2666"/>
        <gml:directedEdge orientation="+" xlink:href="#1202"/>
        <gml:directedEdge orientation="-" xlink:href="#1196" rcr:neighbour="2760"/>
        <gml:directedEdge orientation="+" xlink:href="#1203"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2520">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1210" rcr:neighbour="2666"/>
        <gml:directedEdge orientation="+" xlink:href="#1211"/>
        <gml:directedEdge orientation="-" xlink:href="#1205" rcr:neighbour="2761"/>
        <gml:directedEdge orientation="+" xlink:href="#1212"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2521">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1216" rcr:neighbour="2762"/>
        <gml:directedEdge orientation="+" xlink:href="#1219"/>
        <gml:directedEdge orientation="+" xlink:href="#1220" rcr:neighbour="2672"/>
        <gml:directedEdge orientation="+" xlink:href="#1221"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2522">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1228" rcr:neighbour="2667"/>
        <gml:directedEdge orientation="+" xlink:href="#1229"/>
        <gml:directedEdge orientation="-" xlink:href="#1223" rcr:neighbour="2763"/>
        <gml:directedEdge orientation="+" xlink:href="#1230"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2523">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1237" rcr:neighbour="2667"/>
        <gml:directedEdge orientation="+" xlink:href="#1238"/>
        <gml:directedEdge orientation="-" xlink:href="#1232" rcr:neighbour="2764"/>
        <gml:directedEdge orientation="+" xlink:href="#1239"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2524">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1243" rcr:neighbour="2765"/>
        <gml:directedEdge orientation="+" xlink:href="#1246"/>
        <gml:directedEdge orientation="+" xlink:href="#1247" rcr:neighbour="2673"/>
        <gml:directedEdge orientation="+" xlink:href="#1248"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2525">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1255" rcr:neighbour="2668"/>
        <gml:directedEdge orientation="+" xlink:href="#1256"/>
        <gml:directedEdge orientation="-" xlink:href="#1250" rcr:neighbour="2766"/>
        <gml:directedEdge orientation="+" xlink:href="#1257"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2526">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1264" rcr:neighbour="2668"/>
        <gml:directedEdge orientation="+" xlink:href="#1265"/>
        <gml:directedEdge orientation="-" xlink:href="#1259" rcr:neighbour="2767"/>
        <gml:directedEdge orientation="+" xlink:href="#1266"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2527">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1270" rcr:neighbour="2768"/>
        <gml:directedEdge orientation="+" xlink:href="#1273"/>
        <gml:directedEdge orientation="+" xlink:href="#1274" rcr:neighbour="2674"/>
        <gml:directedEdge orientation="+" xlink:href="#1275"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2528">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1282" rcr:neighbour="2669"/>
        <gml:directedEdge orientation="+" xlink:href="#1283"/>
        <gml:directedEdge orientation="-" xlink:href="#1277" rcr:neighbour="2769"/>
        <gml:directedEdge orientation="+" xlink:href="#1284"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2529">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1291" rcr:neighbour="2669"/>
        <gml:directedEdge orientation="+" xlink:href="#1292"/>
        <gml:directedEdge orientation="-" xlink:href="#1286" rcr:neighbour="2770"/>
        <gml:directedEdge orientation="+" xlink:href="#1293"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2530">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1297" rcr:neighbour="2771"/>
        <gml:directedEdge orientation="+" xlink:href="#1300"/>
        <gml:directedEdge orientation="+" xlink:href="#1301" rcr:neighbour="2675"/>
        <gml:directedEdge orientation="+" xlink:href="#1302"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2531">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1309" rcr:neighbour="2670"/>
        <gml:directedEdge orientation="+" xlink:href="#1310"/>
        <gml:directedEdge orientation="-" xlink:href="#1304" rcr:neighbour="2772"/>
        <gml:directedEdge orientation="+" xlink:href="#1311"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2532">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1318" rcr:neighbour="2670"/>
        <gml:directedEdge orientation="+" xlink:href="#1319"/>
        <gml:directedEdge orientation="-" xlink:href="#1313" rcr:neighbour="2773"/>
        <gml:directedEdge orientation="+" xlink:href="#1320"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2533">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1324" rcr:neighbour="2774"/>
        <gml:directedEdge orientation="+" xlink:href="#1327"/>
        <gml:directedEdge orientation="+" xlink:href="#1328" rcr:neighbour="2676"/>
        <gml:directedEdge orientation="+" xlink:href="#1329"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2534">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1336" rcr:neighbour="2671"/>
        <gml:directedEdge orientation="+" xlink:href="#1337"/>
        <gml:directedEdge orientation="-" xlink:href="#1331" rcr:neighbour="2775"/>
        <gml:directedEdge orientation="+" xlink:href="#1338"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2535">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1345" rcr:neighbour="2671"/>
        <gml:directedEdge orientation="+" xlink:href="#1346"/>
        <gml:directedEdge orientation="-" xlink:href="#1340" rcr:neighbour="2776"/>
        <gml:directedEdge orientation="+" xlink:href="#1347"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2536">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1351" rcr:neighbour="2777"/>
        <gml:directedEdge orientation="+" xlink:href="#1354"/>
        <gml:directedEdge orientation="+" xlink:href="#1355" rcr:neighbour="2677"/>
        <gml:directedEdge orientation="+" xlink:href="#1356"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2537">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1363" rcr:neighbour="2672"/>
        <gml:directedEdge orientation="+" xlink:href="#1364"/>
        <gml:directedEdge orientation="-" xlink:href="#1358" rcr:neighbour="2778"/>
        <gml:directedEdge orientation="+" xlink:href="#1365"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2538">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1372" rcr:neighbour="2672"/>
        <gml:directedEdge orientation="+" xlink:href="#1373"/>
        <gml:directedEdge orientation="-" xlink:href="#1367" rcr:neighbour="2779"/>
        <gml:directedEdge orientation="+" xlink:href="#1374"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2539">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1378" rcr:neighbour="2780"/>
        <gml:directedEdge orientation="+" xlink:href="#1381"/>
        <gml:directedEdge orientation="+" xlink:href="#1382" rcr:neighbour="2678"/>
        <gml:directedEdge orientation="+" xlink:href="#1383"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2540">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1390" rcr:neighbour="2673"/>
        <gml:directedEdge orientation="+" xlink:href="#1391"/>
        <gml:directedEdge orientation="-" xlink:href="#1385" rcr:neighbour="2781"/>
        <gml:directedEdge orientation="+" xlink:href="#1392"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2541">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1399" rcr:neighbour="2673"/>
        <gml:directedEdge orientation="+" xlink:href="#1400"/>
        <gml:directedEdge orientation="-" xlink:href="#1394" rcr:neighbour="2782"/>
        <gml:directedEdge orientation="+" xlink:href="#1401"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2542">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1405" rcr:neighbour="2783"/>
        <gml:directedEdge orientation="+" xlink:href="#1408"/>
        <gml:directedEdge orientation="+" xlink:href="#1409" rcr:neighbour="2679"/>
        <gml:directedEdge orientation="+" xlink:href="#1410"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2543">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1417" rcr:neighbour="2674"/>
        <gml:directedEdge orientation="+" xlink:href="#1418"/>
        <gml:directedEdge orientation="-" xlink:href="#1412" rcr:neighbour="2784"/>
        <gml:directedEdge orientation="+" xlink:href="#1419"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2544">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1426" rcr:neighbour="2674"/>
        <gml:directedEdge orientation="+" xlink:href="#1427"/>
        <gml:directedEdge orientation="-" xlink:href="#1421" rcr:neighbour="2785"/>
        <gml:directedEdge orientation="+" xlink:href="#1428"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2545">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1432" rcr:neighbour="2786"/>
        <gml:directedEdge orientation="+" xlink:href="#1435"/>
        <gml:directedEdge orientation="+" xlink:href="#1436" rcr:neighbour="2680"/>
        <gml:directedEdge orientation="+" xlink:href="#1437"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2546">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1444" rcr:neighbour="2675"/>
        <gml:directedEdge orientation="+" xlink:href="#1445"/>
        <gml:directedEdge orientation="-" xlink:href="#1439" rcr:neighbour="2787"/>
        <gml:directedEdge orientation="+" xlink:href="#1446"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2547">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1453" rcr:neighbour="2675"/>
        <gml:directedEdge orientation="+" xlink:href="#1454"/>
        <gml:directedEdge orientation="-" xlink:href="#1448" rcr:neighbour="2788"/>
        <gml:directedEdge orientation="+" xlink:href="#1455"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2548">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1459" rcr:neighbour="2789"/>
        <gml:directedEdge orientation="+" xlink:href="#1462"/>
        <gml:directedEdge orientation="+" xlink:href="#1463" rcr:neighbour="2681"/>
        <gml:directedEdge orientation="+" xlink:href="#1464"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2549">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1471" rcr:neighbour="2676"/>
        <gml:directedEdge orientation="+" xlink:href="#1472"/>
        <gml:directedEdge orientation="-" xlink:href="#1466" rcr:neighbour="2790"/>
        <gml:directedEdge orientation="+" xlink:href="#1473"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2550">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1480" rcr:neighbour="2676"/>
        <gml:directedEdge orientation="+" xlink:href="#1481"/>
        <gml:directedEdge orientation="-" xlink:href="#1475" rcr:neighbour="2791"/>
        <gml:directedEdge orientation="+" xlink:href="#1482"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2551">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1486" rcr:neighbour="2792"/>
        <gml:directedEdge orientation="+" xlink:href="#1489"/>
        <gml:directedEdge orientation="+" xlink:href="#1490" rcr:neighbour="2682"/>
        <gml:directedEdge orientation="+" xlink:href="#1491"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2552">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1498" rcr:neighbour="2677"/>
        <gml:directedEdge orientation="+" xlink:href="#1499"/>
        <gml:directedEdge orientation="-" xlink:href="#1493" rcr:neighbour="2793"/>
        <gml:directedEdge orientation="+" xlink:href="#1500"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2553">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1507" rcr:neighbour="2677"/>
        <gml:directedEdge orientation="+" xlink:href="#1508"/>
        <gml:directedEdge orientation="-" xlink:href="#1502" rcr:neighbour="2794"/>
        <gml:directedEdge orientation="+" xlink:href="#1509"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2554">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1513" rcr:neighbour="2795"/>
        <gml:directedEdge orientation="+" xlink:href="#1516"/>
        <gml:directedEdge orientation="+" xlink:href="#1517" rcr:neighbour="2683"/>
        <gml:directedEdge orientation="+" xlink:href="#1518"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2555">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1525" rcr:neighbour="2678"/>
        <gml:directedEdge orientation="+" xlink:href="#1526"/>
        <gml:directedEdge orientation="-" xlink:href="#1520" rcr:neighbour="2796"/>
        <gml:directedEdge orientation="+" xlink:href="#1527"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2556">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1534" rcr:neighbour="2678"/>
        <gml:directedEdge orientation="+" xlink:href="#1535"/>
        <gml:directedEdge orientation="-" xlink:href="#1529" rcr:neighbour="2797"/>
        <gml:directedEdge orientation="+" xlink:href="#1536"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2557">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1540" rcr:neighbour="2798"/>
        <gml:directedEdge orientation="+" xlink:href="#1543"/>
        <gml:directedEdge orientation="+" xlink:href="#1544" rcr:neighbour="2684"/>
        <gml:directedEdge orientation="+" xlink:href="#1545"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2558">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1552" rcr:neighbour="2679"/>
        <gml:directedEdge orientation="+" xlink:href="#1553"/>
        <gml:directedEdge orientation="-" xlink:href="#1547" rcr:neighbour="2799"/>
        <gml:directedEdge orientation="+" xlink:href="#1554"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2559">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1561" rcr:neighbour="2679"/>
        <gml:directedEdge orientation="+" xlink:href="#1562"/>
        <gml:directedEdge orientation="-" xlink:href="#1556" rcr:neighbour="2800"/>
        <gml:directedEdge orientation="+" xlink:href="#1563"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2560">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1567" rcr:neighbour="2801"/>
        <gml:directedEdge orientation="+" xlink:href="#1570"/>
        <gml:directedEdge orientation="+" xlink:href="#1571" rcr:neighbour="2685"/>
        <gml:directedEdge orientation="+" xlink:href="#1572"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2561">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1579" rcr:neighbour="2680"/>
        <gml:directedEdge orientation="+" xlink:href="#1580"/>
        <gml:directedEdge orientation="-" xlink:href="#1574" rcr:neighbour="2802"/>
        <gml:directedEdge orientation="+" xlink:href="#1581"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2562">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1588" rcr:neighbour="2680"/>
        <gml:directedEdge orientation="+" xlink:href="#1589"/>
        <gml:directedEdge orientation="-" xlink:href="#1583" rcr:neighbour="2803"/>
        <gml:directedEdge orientation="+" xlink:href="#1590"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2563">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1594" rcr:neighbour="2804"/>
        <gml:directedEdge orientation="+" xlink:href="#1597"/>
        <gml:directedEdge orientation="+" xlink:href="#1598" rcr:neighbour="2686"/>
        <gml:directedEdge orientation="+" xlink:href="#1599"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2564">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1606" rcr:neighbour="2681"/>
        <gml:directedEdge orientation="+" xlink:href="#1607"/>
        <gml:directedEdge orientation="-" xlink:href="#1601" rcr:neighbour="2805"/>
        <gml:directedEdge orientation="+" xlink:href="#1608"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2565">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1615" rcr:neighbour="2681"/>
        <gml:directedEdge orientation="+" xlink:href="#1616"/>
        <gml:directedEdge orientation="-" xlink:href="#1610" rcr:neighbour="2806"/>
        <gml:directedEdge orientation="+" xlink:href="#1617"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2566">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1621" rcr:neighbour="2807"/>
        <gml:directedEdge orientation="+" xlink:href="#1624"/>
        <gml:directedEdge orientation="+" xlink:href="#1625" rcr:neighbour="2687"/>
        <gml:directedEdge orientation="+" xlink:href="#1626"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2567">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1633" rcr:neighbour="2682"/>
        <gml:directedEdge orientation="+" xlink:href="#1634"/>
        <gml:directedEdge orientation="-" xlink:href="#1628" rcr:neighbour="2808"/>
        <gml:directedEdge orientation="+" xlink:href="#1635"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2568">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1642" rcr:neighbour="2682"/>
        <gml:directedEdge orientation="+" xlink:href="#1643"/>
        <gml:directedEdge orientation="-" xlink:href="#1637" rcr:neighbour="2809"/>
        <gml:directedEdge orientation="+" xlink:href="#1644"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2569">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1648" rcr:neighbour="2810"/>
        <gml:directedEdge orientation="+" xlink:href="#1651"/>
        <gml:directedEdge orientation="+" xlink:href="#1652" rcr:neighbour="2688"/>
        <gml:directedEdge orientation="+" xlink:href="#1653"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2570">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1660" rcr:neighbour="2683"/>
        <gml:directedEdge orientation="+" xlink:href="#1661"/>
        <gml:directedEdge orientation="-" xlink:href="#1655" rcr:neighbour="2811"/>
        <gml:directedEdge orientation="+" xlink:href="#1662"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2571">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1669" rcr:neighbour="2683"/>
        <gml:directedEdge orientation="+" xlink:href="#1670"/>
        <gml:directedEdge orientation="-" xlink:href="#1664" rcr:neighbour="2812"/>
        <gml:directedEdge orientation="+" xlink:href="#1671"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2572">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1675" rcr:neighbour="2813"/>
        <gml:directedEdge orientation="+" xlink:href="#1678"/>
        <gml:directedEdge orientation="+" xlink:href="#1679" rcr:neighbour="2689"/>
        <gml:directedEdge orientation="+" xlink:href="#1680"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2573">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1687" rcr:neighbour="2684"/>
        <gml:directedEdge orientation="+" xlink:href="#1688"/>
        <gml:directedEdge orientation="-" xlink:href="#1682" rcr:neighbour="2814"/>
        <gml:directedEdge orientation="+" xlink:href="#1689"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2574">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1696" rcr:neighbour="2684"/>
        <gml:directedEdge orientation="+" xlink:href="#1697"/>
        <gml:directedEdge orientation="-" xlink:href="#1691" rcr:neighbour="2815"/>
        <gml:directedEdge orientation="+" xlink:href="#1698"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2575">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1702" rcr:neighbour="2816"/>
        <gml:directedEdge orientation="+" xlink:href="#1705"/>
        <gml:directedEdge orientation="+" xlink:href="#1706" rcr:neighbour="2690"/>
        <gml:directedEdge orientation="+" xlink:href="#1707"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2576">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1714" rcr:neighbour="2685"/>
        <gml:directedEdge orientation="+" xlink:href="#1715"/>
        <gml:directedEdge orientation="-" xlink:href="#1709" rcr:neighbour="2817"/>
        <gml:directedEdge orientation="+" xlink:href="#1716"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2577">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1723" rcr:neighbour="2685"/>
        <gml:directedEdge orientation="+" xlink:href="#1724"/>
        <gml:directedEdge orientation="-" xlink:href="#1718" rcr:neighbour="2818"/>
        <gml:directedEdge orientation="+" xlink:href="#1725"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2578">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1729" rcr:neighbour="2819"/>
        <gml:directedEdge orientation="+" xlink:href="#1732"/>
        <gml:directedEdge orientation="+" xlink:href="#1733" rcr:neighbour="2691"/>
        <gml:directedEdge orientation="+" xlink:href="#1734"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2579">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1741" rcr:neighbour="2686"/>
        <gml:directedEdge orientation="+" xlink:href="#1742"/>
        <gml:directedEdge orientation="-" xlink:href="#1736" rcr:neighbour="2820"/>
        <gml:directedEdge orientation="+" xlink:href="#1743"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2580">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1750" rcr:neighbour="2686"/>
        <gml:directedEdge orientation="+" xlink:href="#1751"/>
        <gml:directedEdge orientation="-" xlink:href="#1745" rcr:neighbour="2821"/>
        <gml:directedEdge orientation="+" xlink:href="#1752"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2581">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1756" rcr:neighbour="2822"/>
        <gml:directedEdge orientation="+" xlink:href="#1759"/>
        <gml:directedEdge orientation="+" xlink:href="#1760" rcr:neighbour="2692"/>
        <gml:directedEdge orientation="+" xlink:href="#1761"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2582">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1768" rcr:neighbour="2687"/>
        <gml:directedEdge orientation="+" xlink:href="#1769"/>
        <gml:directedEdge orientation="-" xlink:href="#1763" rcr:neighbour="2823"/>
        <gml:directedEdge orientation="+" xlink:href="#1770"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2583">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1777" rcr:neighbour="2687"/>
        <gml:directedEdge orientation="+" xlink:href="#1778"/>
        <gml:directedEdge orientation="-" xlink:href="#1772" rcr:neighbour="2824"/>
        <gml:directedEdge orientation="+" xlink:href="#1779"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2584">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1783" rcr:neighbour="2825"/>
        <gml:directedEdge orientation="+" xlink:href="#1786"/>
        <gml:directedEdge orientation="+" xlink:href="#1787" rcr:neighbour="2693"/>
        <gml:directedEdge orientation="+" xlink:href="#1788"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2585">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1795" rcr:neighbour="2688"/>
        <gml:directedEdge orientation="+" xlink:href="#1796"/>
        <gml:directedEdge orientation="-" xlink:href="#1790" rcr:neighbour="2826"/>
        <gml:directedEdge orientation="+" xlink:href="#1797"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2586">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1804" rcr:neighbour="2688"/>
        <gml:directedEdge orientation="+" xlink:href="#1805"/>
        <gml:directedEdge orientation="-" xlink:href="#1799" rcr:neighbour="2827"/>
        <gml:directedEdge orientation="+" xlink:href="#1806"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2587">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1810" rcr:neighbour="2828"/>
        <gml:directedEdge orientation="+" xlink:href="#1813"/>
        <gml:directedEdge orientation="+" xlink:href="#1814" rcr:neighbour="2694"/>
        <gml:directedEdge orientation="+" xlink:href="#1815"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2588">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1822" rcr:neighbour="2689"/>
        <gml:directedEdge orientation="+" xlink:href="#1823"/>
        <gml:directedEdge orientation="-" xlink:href="#1817" rcr:neighbour="2829"/>
        <gml:directedEdge orientation="+" xlink:href="#1824"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2589">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1831" rcr:neighbour="2689"/>
        <gml:directedEdge orientation="+" xlink:href="#1832"/>
        <gml:directedEdge orientation="-" xlink:href="#1826" rcr:neighbour="2830"/>
        <gml:directedEdge orientation="+" xlink:href="#1833"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2590">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1837" rcr:neighbour="2831"/>
        <gml:directedEdge orientation="+" xlink:href="#1840"/>
        <gml:directedEdge orientation="+" xlink:href="#1841" rcr:neighbour="2695"/>
        <gml:directedEdge orientation="+" xlink:href="#1842"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2591">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1849" rcr:neighbour="2690"/>
        <gml:directedEdge orientation="+" xlink:href="#1850"/>
        <gml:directedEdge orientation="-" xlink:href="#1844" rcr:neighbour="2832"/>
        <gml:directedEdge orientation="+" xlink:href="#1851"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2592">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1858" rcr:neighbour="2690"/>
        <gml:directedEdge orientation="+" xlink:href="#1859"/>
        <gml:directedEdge orientation="-" xlink:href="#1853" rcr:neighbour="2833"/>
        <gml:directedEdge orientation="+" xlink:href="#1860"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2593">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1864" rcr:neighbour="2834"/>
        <gml:directedEdge orientation="+" xlink:href="#1867"/>
        <gml:directedEdge orientation="+" xlink:href="#1868" rcr:neighbour="2696"/>
        <gml:directedEdge orientation="+" xlink:href="#1869"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2594">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1876" rcr:neighbour="2691"/>
        <gml:directedEdge orientation="+" xlink:href="#1877"/>
        <gml:directedEdge orientation="-" xlink:href="#1871" rcr:neighbour="2835"/>
        <gml:directedEdge orientation="+" xlink:href="#1878"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2595">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1885" rcr:neighbour="2691"/>
        <gml:directedEdge orientation="+" xlink:href="#1886"/>
        <gml:directedEdge orientation="-" xlink:href="#1880" rcr:neighbour="2836"/>
        <gml:directedEdge orientation="+" xlink:href="#1887"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2596">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1891" rcr:neighbour="2837"/>
        <gml:directedEdge orientation="+" xlink:href="#1894"/>
        <gml:directedEdge orientation="+" xlink:href="#1895" rcr:neighbour="2697"/>
        <gml:directedEdge orientation="+" xlink:href="#1896"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2597">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1903" rcr:neighbour="2692"/>
        <gml:directedEdge orientation="+" xlink:href="#1904"/>
        <gml:directedEdge orientation="-" xlink:href="#1898" rcr:neighbour="2838"/>
        <gml:directedEdge orientation="+" xlink:href="#1905"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2598">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1912" rcr:neighbour="2692"/>
        <gml:directedEdge orientation="+" xlink:href="#1913"/>
        <gml:directedEdge orientation="-" xlink:href="#1907" rcr:neighbour="2839"/>
        <gml:directedEdge orientation="+" xlink:href="#1914"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2599">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1918" rcr:neighbour="2840"/>
        <gml:directedEdge orientation="+" xlink:href="#1921"/>
        <gml:directedEdge orientation="+" xlink:href="#1922" rcr:neighbour="2698"/>
        <gml:directedEdge orientation="+" xlink:href="#1923"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2600">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1930" rcr:neighbour="2693"/>
        <gml:directedEdge orientation="+" xlink:href="#1931"/>
        <gml:directedEdge orientation="-" xlink:href="#1925" rcr:neighbour="2841"/>
        <gml:directedEdge orientation="+" xlink:href="#1932"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2601">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1939" rcr:neighbour="2693"/>
        <gml:directedEdge orientation="+" xlink:href="#1940"/>
        <gml:directedEdge orientation="-" xlink:href="#1934" rcr:neighbour="2842"/>
        <gml:directedEdge orientation="+" xlink:href="#1941"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2602">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1945" rcr:neighbour="2843"/>
        <gml:directedEdge orientation="+" xlink:href="#1948"/>
        <gml:directedEdge orientation="+" xlink:href="#1949" rcr:neighbour="2699"/>
        <gml:directedEdge orientation="+" xlink:href="#1950"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2603">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1957" rcr:neighbour="2694"/>
        <gml:directedEdge orientation="+" xlink:href="#1958"/>
        <gml:directedEdge orientation="-" xlink:href="#1952" rcr:neighbour="2844"/>
        <gml:directedEdge orientation="+" xlink:href="#1959"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2604">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1966" rcr:neighbour="2694"/>
        <gml:directedEdge orientation="+" xlink:href="#1967"/>
        <gml:directedEdge orientation="-" xlink:href="#1961" rcr:neighbour="2845"/>
        <gml:directedEdge orientation="+" xlink:href="#1968"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2605">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1972" rcr:neighbour="2846"/>
        <gml:directedEdge orientation="+" xlink:href="#1975"/>
        <gml:directedEdge orientation="+" xlink:href="#1976" rcr:neighbour="2700"/>
        <gml:directedEdge orientation="+" xlink:href="#1977"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2606">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1984" rcr:neighbour="2695"/>
        <gml:directedEdge orientation="+" xlink:href="#1985"/>
        <gml:directedEdge orientation="-" xlink:href="#1979" rcr:neighbour="2847"/>
        <gml:directedEdge orientation="+" xlink:href="#1986"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2607">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1993" rcr:neighbour="2695"/>
        <gml:directedEdge orientation="+" xlink:href="#1994"/>
        <gml:directedEdge orientation="-" xlink:href="#1988" rcr:neighbour="2848"/>
        <gml:directedEdge orientation="+" xlink:href="#1995"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2608">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#1999" rcr:neighbour="2849"/>
        <gml:directedEdge orientation="+" xlink:href="#2002"/>
        <gml:directedEdge orientation="+" xlink:href="#2003" rcr:neighbour="2701"/>
        <gml:directedEdge orientation="+" xlink:href="#2004"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2609">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2011" rcr:neighbour="2696"/>
        <gml:directedEdge orientation="+" xlink:href="#2012"/>
        <gml:directedEdge orientation="-" xlink:href="#2006" rcr:neighbour="2850"/>
        <gml:directedEdge orientation="+" xlink:href="#2013"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2610">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2020" rcr:neighbour="2696"/>
        <gml:directedEdge orientation="+" xlink:href="#2021"/>
        <gml:directedEdge orientation="-" xlink:href="#2015" rcr:neighbour="2851"/>
        <gml:directedEdge orientation="+" xlink:href="#2022"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2611">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2026" rcr:neighbour="2852"/>
        <gml:directedEdge orientation="+" xlink:href="#2029"/>
        <gml:directedEdge orientation="+" xlink:href="#2030" rcr:neighbour="2702"/>
        <gml:directedEdge orientation="+" xlink:href="#2031"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2612">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2032"/>
        <gml:directedEdge orientation="+" xlink:href="#2033" rcr:neighbour="2661"/>
        <gml:directedEdge orientation="+" xlink:href="#2034" rcr:neighbour="2703"/>
        <gml:directedEdge orientation="+" xlink:href="#2035"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2613">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2036"/>
        <gml:directedEdge orientation="+" xlink:href="#2037" rcr:neighbour="2662"/>
        <gml:directedEdge orientation="+" xlink:href="#2038" rcr:neighbour="2704"/>
        <gml:directedEdge orientation="+" xlink:href="#2039" rcr:neighbour="2661"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2614">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2040"/>
        <gml:directedEdge orientation="+" xlink:href="#2041" rcr:neighbour="2663"/>
        <gml:directedEdge orientation="+" xlink:href="#2042" rcr:neighbour="2705"/>
        <gml:directedEdge orientation="+" xlink:href="#2043" rcr:neighbour="2662"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2615">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2044"/>
        <gml:directedEdge orientation="+" xlink:href="#2045" rcr:neighbour="2664"/>
        <gml:directedEdge orientation="+" xlink:href="#2046" rcr:neighbour="2706"/>
        <gml:directedEdge orientation="+" xlink:href="#2047" rcr:neighbour="2663"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2616">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2048"/>
        <gml:directedEdge orientation="+" xlink:href="#2049" rcr:neighbour="2665"/>
        <gml:directedEdge orientation="+" xlink:href="#2050" rcr:neighbour="2707"/>
        <gml:directedEdge orientation="+" xlink:href="#2051" rcr:neighbour="2664"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2617">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2052"/>
        <gml:directedEdge orientation="+" xlink:href="#2053" rcr:neighbour="2666"/>
        <gml:directedEdge orientation="+" xlink:href="#2054" rcr:neighbour="2708"/>
        <gml:directedEdge orientation="+" xlink:href="#2055" rcr:neighbour="2665"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2618">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2056"/>
        <gml:directedEdge orientation="+" xlink:href="#2057"/>
        <gml:directedEdge orientation="+" xlink:href="#2058" rcr:neighbour="2709"/>
        <gml:directedEdge orientation="+" xlink:href="#2059" rcr:neighbour="2666"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2619">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2060" rcr:neighbour="2703"/>
        <gml:directedEdge orientation="+" xlink:href="#2061" rcr:neighbour="2667"/>
        <gml:directedEdge orientation="+" xlink:href="#2062" rcr:neighbour="2710"/>
        <gml:directedEdge orientation="+" xlink:href="#2063"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2620">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2064" rcr:neighbour="2704"/>
        <gml:directedEdge orientation="+" xlink:href="#2065" rcr:neighbour="2668"/>
        <gml:directedEdge orientation="+" xlink:href="#2066" rcr:neighbour="2711"/>
        <gml:directedEdge orientation="+" xlink:href="#2067" rcr:neighbour="2667"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2621">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2068" rcr:neighbour="2705"/>
        <gml:directedEdge orientation="+" xlink:href="#2069" rcr:neighbour="2669"/>
        <gml:directedEdge orientation="+" xlink:href="#2070" rcr:neighbour="2712"/>
        <gml:directedEdge orientation="+" xlink:href="#2071" rcr:neighbour="2668"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2622">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2072" rcr:neighbour="2706"/>
        <gml:directedEdge orientation="+" xlink:href="#2073" rcr:neighbour="2670"/>
        <gml:directedEdge orientation="+" xlink:href="#2074" rcr:neighbour="2713"/>
        <gml:directedEdge orientation="+" xlink:href="#2075" rcr:neighbour="2669"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2623">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2076" rcr:neighbour="2707"/>
        <gml:directedEdge orientation="+" xlink:href="#2077" rcr:neighbour="2671"/>
        <gml:directedEdge orientation="+" xlink:href="#2078" rcr:neighbour="2714"/>
        <gml:directedEdge orientation="+" xlink:href="#2079" rcr:neighbour="2670"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2624">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2080" rcr:neighbour="2708"/>
        <gml:directedEdge orientation="+" xlink:href="#2081" rcr:neighbour="2672"/>
        <gml:directedEdge orientation="+" xlink:href="#2082" rcr:neighbour="2715"/>
        <gml:directedEdge orientation="+" xlink:href="#2083" rcr:neighbour="2671"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2625">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2084" rcr:neighbour="2709"/>
        <gml:directedEdge orientation="+" xlink:href="#2085"/>
        <gml:directedEdge orientation="+" xlink:href="#2086" rcr:neighbour="2716"/>
        <gml:directedEdge orientation="+" xlink:href="#2087" rcr:neighbour="2672"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2626">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2088" rcr:neighbour="2710"/>
        <gml:directedEdge orientation="+" xlink:href="#2089" rcr:neighbour="2673"/>
        <gml:directedEdge orientation="+" xlink:href="#2090" rcr:neighbour="2717"/>
        <gml:directedEdge orientation="+" xlink:href="#2091"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2627">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2092" rcr:neighbour="2711"/>
        <gml:directedEdge orientation="+" xlink:href="#2093" rcr:neighbour="2674"/>
        <gml:directedEdge orientation="+" xlink:href="#2094" rcr:neighbour="2718"/>
        <gml:directedEdge orientation="+" xlink:href="#2095" rcr:neighbour="2673"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2628">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2096" rcr:neighbour="2712"/>
        <gml:directedEdge orientation="+" xlink:href="#2097" rcr:neighbour="2675"/>
        <gml:directedEdge orientation="+" xlink:href="#2098" rcr:neighbour="2719"/>
        <gml:directedEdge orientation="+" xlink:href="#2099" rcr:neighbour="2674"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2629">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2100" rcr:neighbour="2713"/>
        <gml:directedEdge orientation="+" xlink:href="#2101" rcr:neighbour="2676"/>
        <gml:directedEdge orientation="+" xlink:href="#2102" rcr:neighbour="2720"/>
        <gml:directedEdge orientation="+" xlink:href="#2103" rcr:neighbour="2675"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2630">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2104" rcr:neighbour="2714"/>
        <gml:directedEdge orientation="+" xlink:href="#2105" rcr:neighbour="2677"/>
        <gml:directedEdge orientation="+" xlink:href="#2106" rcr:neighbour="2721"/>
        <gml:directedEdge orientation="+" xlink:href="#2107" rcr:neighbour="2676"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2631">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2108" rcr:neighbour="2715"/>
        <gml:directedEdge orientation="+" xlink:href="#2109" rcr:neighbour="2678"/>
        <gml:directedEdge orientation="+" xlink:href="#2110" rcr:neighbour="2722"/>
        <gml:directedEdge orientation="+" xlink:href="#2111" rcr:neighbour="2677"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2632">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2112" rcr:neighbour="2716"/>
        <gml:directedEdge orientation="+" xlink:href="#2113"/>
        <gml:directedEdge orientation="+" xlink:href="#2114" rcr:neighbour="2723"/>
        <gml:directedEdge orientation="+" xlink:href="#2115" rcr:neighbour="2678"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2633">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2116" rcr:neighbour="2717"/>
        <gml:directedEdge orientation="+" xlink:href="#2117" rcr:neighbour="2679"/>
        <gml:directedEdge orientation="+" xlink:href="#2118" rcr:neighbour="2724"/>
        <gml:directedEdge orientation="+" xlink:href="#2119"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2634">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2120" rcr:neighbour="2718"/>
        <gml:directedEdge orientation="+" xlink:href="#2121" rcr:neighbour="2680"/>
        <gml:directedEdge orientation="+" xlink:href="#2122" rcr:neighbour="2725"/>
        <gml:directedEdge orientation="+" xlink:href="#2123" rcr:neighbour="2679"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2635">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2124" rcr:neighbour="2719"/>
        <gml:directedEdge orientation="+" xlink:href="#2125" rcr:neighbour="2681"/>
        <gml:directedEdge orientation="+" xlink:href="#2126" rcr:neighbour="2726"/>
        <gml:directedEdge orientation="+" xlink:href="#2127" rcr:neighbour="2680"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2636">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2128" rcr:neighbour="2720"/>
        <gml:directedEdge orientation="+" xlink:href="#2129" rcr:neighbour="2682"/>
        <gml:directedEdge orientation="+" xlink:href="#2130" rcr:neighbour="2727"/>
        <gml:directedEdge orientation="+" xlink:href="#2131" rcr:neighbour="2681"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2637">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2132" rcr:neighbour="2721"/>
        <gml:directedEdge orientation="+" xlink:href="#2133" rcr:neighbour="2683"/>
        <gml:directedEdge orientation="+" xlink:href="#2134" rcr:neighbour="2728"/>
        <gml:directedEdge orientation="+" xlink:href="#2135" rcr:neighbour="2682"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2638">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2136" rcr:neighbour="2722"/>
        <gml:directedEdge orientation="+" xlink:href="#2137" rcr:neighbour="2684"/>
        <gml:directedEdge orientation="+" xlink:href="#2138" rcr:neighbour="2729"/>
        <gml:directedEdge orientation="+" xlink:href="#2139" rcr:neighbour="2683"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2639">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2140" rcr:neighbour="2723"/>
        <gml:directedEdge orientation="+" xlink:href="#2141"/>
        <gml:directedEdge orientation="+" xlink:href="#2142" rcr:neighbour="2730"/>
        <gml:directedEdge orientation="+" xlink:href="#2143" rcr:neighbour="2684"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2640">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2144" rcr:neighbour="2724"/>
        <gml:directedEdge orientation="+" xlink:href="#2145" rcr:neighbour="2685"/>
        <gml:directedEdge orientation="+" xlink:href="#2146" rcr:neighbour="2731"/>
        <gml:directedEdge orientation="+" xlink:href="#2147"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2641">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2148" rcr:neighbour="2725"/>
        <gml:directedEdge orientation="+" xlink:href="#2149" rcr:neighbour="2686"/>
        <gml:directedEdge orientation="+" xlink:href="#2150" rcr:neighbour="2732"/>
        <gml:directedEdge orientation="+" xlink:href="#2151" rcr:neighbour="2685"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2642">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2152" rcr:neighbour="2726"/>
        <gml:directedEdge orientation="+" xlink:href="#2153" rcr:neighbour="2687"/>
        <gml:directedEdge orientation="+" xlink:href="#2154" rcr:neighbour="2733"/>
        <gml:directedEdge orientation="+" xlink:href="#2155" rcr:neighbour="2686"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2643">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2156" rcr:neighbour="2727"/>
        <gml:directedEdge orientation="+" xlink:href="#2157" rcr:neighbour="2688"/>
        <gml:directedEdge orientation="+" xlink:href="#2158" rcr:neighbour="2734"/>
        <gml:directedEdge orientation="+" xlink:href="#2159" rcr:neighbour="2687"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2644">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2160" rcr:neighbour="2728"/>
        <gml:directedEdge orientation="+" xlink:href="#2161" rcr:neighbour="2689"/>
        <gml:directedEdge orientation="+" xlink:href="#2162" rcr:neighbour="2735"/>
        <gml:directedEdge orientation="+" xlink:href="#2163" rcr:neighbour="2688"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2645">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2164" rcr:neighbour="2729"/>
        <gml:directedEdge orientation="+" xlink:href="#2165" rcr:neighbour="2690"/>
        <gml:directedEdge orientation="+" xlink:href="#2166" rcr:neighbour="2736"/>
        <gml:directedEdge orientation="+" xlink:href="#2167" rcr:neighbour="2689"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2646">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2168" rcr:neighbour="2730"/>
        <gml:directedEdge orientation="+" xlink:href="#2169"/>
        <gml:directedEdge orientation="+" xlink:href="#2170" rcr:neighbour="2737"/>
        <gml:directedEdge orientation="+" xlink:href="#2171" rcr:neighbour="2690"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2647">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2172" rcr:neighbour="2731"/>
        <gml:directedEdge orientation="+" xlink:href="#2173" rcr:neighbour="2691"/>
        <gml:directedEdge orientation="+" xlink:href="#2174" rcr:neighbour="2738"/>
        <gml:directedEdge orientation="+" xlink:href="#2175"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2648">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2176" rcr:neighbour="2732"/>
        <gml:directedEdge orientation="+" xlink:href="#2177" rcr:neighbour="2692"/>
        <gml:directedEdge orientation="+" xlink:href="#2178" rcr:neighbour="2739"/>
        <gml:directedEdge orientation="+" xlink:href="#2179" rcr:neighbour="2691"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2649">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2180" rcr:neighbour="2733"/>
        <gml:directedEdge orientation="+" xlink:href="#2181" rcr:neighbour="2693"/>
        <gml:directedEdge orientation="+" xlink:href="#2182" rcr:neighbour="2740"/>
        <gml:directedEdge orientation="+" xlink:href="#2183" rcr:neighbour="2692"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2650">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2184" rcr:neighbour="2734"/>
        <gml:directedEdge orientation="+" xlink:href="#2185" rcr:neighbour="2694"/>
        <gml:directedEdge orientation="+" xlink:href="#2186" rcr:neighbour="2741"/>
        <gml:directedEdge orientation="+" xlink:href="#2187" rcr:neighbour="2693"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2651">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2188" rcr:neighbour="2735"/>
        <gml:directedEdge orientation="+" xlink:href="#2189" rcr:neighbour="2695"/>
        <gml:directedEdge orientation="+" xlink:href="#2190" rcr:neighbour="2742"/>
        <gml:directedEdge orientation="+" xlink:href="#2191" rcr:neighbour="2694"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2652">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2192" rcr:neighbour="2736"/>
        <gml:directedEdge orientation="+" xlink:href="#2193" rcr:neighbour="2696"/>
        <gml:directedEdge orientation="+" xlink:href="#2194" rcr:neighbour="2743"/>
        <gml:directedEdge orientation="+" xlink:href="#2195" rcr:neighbour="2695"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2653">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2196" rcr:neighbour="2737"/>
        <gml:directedEdge orientation="+" xlink:href="#2197"/>
        <gml:directedEdge orientation="+" xlink:href="#2198" rcr:neighbour="2744"/>
        <gml:directedEdge orientation="+" xlink:href="#2199" rcr:neighbour="2696"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2654">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2200" rcr:neighbour="2738"/>
        <gml:directedEdge orientation="+" xlink:href="#2201" rcr:neighbour="2697"/>
        <gml:directedEdge orientation="+" xlink:href="#2202"/>
        <gml:directedEdge orientation="+" xlink:href="#2203"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2655">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2204" rcr:neighbour="2739"/>
        <gml:directedEdge orientation="+" xlink:href="#2205" rcr:neighbour="2698"/>
        <gml:directedEdge orientation="+" xlink:href="#2206"/>
        <gml:directedEdge orientation="+" xlink:href="#2207" rcr:neighbour="2697"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2656">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2208" rcr:neighbour="2740"/>
        <gml:directedEdge orientation="+" xlink:href="#2209" rcr:neighbour="2699"/>
        <gml:directedEdge orientation="+" xlink:href="#2210"/>
        <gml:directedEdge orientation="+" xlink:href="#2211" rcr:neighbour="2698"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2657">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2212" rcr:neighbour="2741"/>
        <gml:directedEdge orientation="+" xlink:href="#2213" rcr:neighbour="2700"/>
        <gml:directedEdge orientation="+" xlink:href="#2214"/>
        <gml:directedEdge orientation="+" xlink:href="#2215" rcr:neighbour="2699"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2658">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2216" rcr:neighbour="2742"/>
        <gml:directedEdge orientation="+" xlink:href="#2217" rcr:neighbour="2701"/>
        <gml:directedEdge orientation="+" xlink:href="#2218"/>
        <gml:directedEdge orientation="+" xlink:href="#2219" rcr:neighbour="2700"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2659">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2220" rcr:neighbour="2743"/>
        <gml:directedEdge orientation="+" xlink:href="#2221" rcr:neighbour="2702"/>
        <gml:directedEdge orientation="+" xlink:href="#2222"/>
        <gml:directedEdge orientation="+" xlink:href="#2223" rcr:neighbour="2701"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2660">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2224" rcr:neighbour="2744"/>
        <gml:directedEdge orientation="+" xlink:href="#2225"/>
        <gml:directedEdge orientation="+" xlink:href="#2226"/>
        <gml:directedEdge orientation="+" xlink:href="#2227" rcr:neighbour="2702"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2661">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2228"/>
        <gml:directedEdge orientation="-" xlink:href="#2039" rcr:neighbour="2613"/>
        <gml:directedEdge orientation="+" xlink:href="#2229"/>
        <gml:directedEdge orientation="-" xlink:href="#1075" rcr:neighbour="2505"/>
        <gml:directedEdge orientation="+" xlink:href="#2230"/>
        <gml:directedEdge orientation="-" xlink:href="#1066" rcr:neighbour="2504"/>
        <gml:directedEdge orientation="+" xlink:href="#2231"/>
        <gml:directedEdge orientation="-" xlink:href="#2033" rcr:neighbour="2612"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2662">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2232"/>
        <gml:directedEdge orientation="-" xlink:href="#2043" rcr:neighbour="2614"/>
        <gml:directedEdge orientation="+" xlink:href="#2233"/>
        <gml:directedEdge orientation="-" xlink:href="#1102" rcr:neighbour="2508"/>
        <gml:directedEdge orientation="+" xlink:href="#2234"/>
        <gml:directedEdge orientation="-" xlink:href="#1093" rcr:neighbour="2507"/>
        <gml:directedEdge orientation="+" xlink:href="#2235"/>
        <gml:directedEdge orientation="-" xlink:href="#2037" rcr:neighbour="2613"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2663">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2236"/>
        <gml:directedEdge orientation="-" xlink:href="#2047" rcr:neighbour="2615"/>
        <gml:directedEdge orientation="+" xlink:href="#2237"/>
        <gml:directedEdge orientation="-" xlink:href="#1129" rcr:neighbour="2511"/>
        <gml:directedEdge orientation="+" xlink:href="#2238"/>
        <gml:directedEdge orientation="-" xlink:href="#1120" rcr:neighbour="2510"/>
        <gml:directedEdge orientation="+" xlink:href="#2239"/>
        <gml:directedEdge orientation="-" xlink:href="#2041" rcr:neighbour="2614"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2664">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2240"/>
        <gml:directedEdge orientation="-" xlink:href="#2051" rcr:neighbour="2616"/>
        <gml:directedEdge orientation="+" xlink:href="#2241"/>
        <gml:directedEdge orientation="-" xlink:href="#1156" rcr:neighbour="2514"/>
        <gml:directedEdge orientation="+" xlink:href="#2242"/>
        <gml:directedEdge orientation="-" xlink:href="#1147" rcr:neighbour="2513"/>
        <gml:directedEdge orientation="+" xlink:href="#2243"/>
        <gml:directedEdge orientation="-" xlink:href="#2045" rcr:neighbour="2615"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2665">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2244"/>
        <gml:directedEdge orientation="-" xlink:href="#2055" rcr:neighbour="2617"/>
        <gml:directedEdge orientation="+" xlink:href="#2245"/>
        <gml:directedEdge orientation="-" xlink:href="#1183" rcr:neighbour="2517"/>
        <gml:directedEdge orientation="+" xlink:href="#2246"/>
        <gml:directedEdge orientation="-" xlink:href="#1174" rcr:neighbour="2516"/>
        <gml:directedEdge orientation="+" xlink:href="#2247"/>
        <gml:directedEdge orientation="-" xlink:href="#2049" rcr:neighbour="2616"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2666">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2248"/>
        <gml:directedEdge orientation="-" xlink:href="#2059" rcr:neighbour="2618"/>
        <gml:directedEdge orientation="+" xlink:href="#2249"/>
        <gml:directedEdge orientation="-" xlink:href="#1210" rcr:neighbour="2520"/>
        <gml:directedEdge orientation="+" xlink:href="#2250"/>
        <gml:directedEdge orientation="-" xlink:href="#1201" rcr:neighbour="2519"/>
        <gml:directedEdge orientation="+" xlink:href="#2251"/>
        <gml:directedEdge orientation="-" xlink:href="#2053" rcr:neighbour="2617"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2667">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2252"/>
        <gml:directedEdge orientation="-" xlink:href="#1085" rcr:neighbour="2506"/>
        <gml:directedEdge orientation="+" xlink:href="#2253"/>
        <gml:directedEdge orientation="-" xlink:href="#2067" rcr:neighbour="2620"/>
        <gml:directedEdge orientation="+" xlink:href="#2254"/>
        <gml:directedEdge orientation="-" xlink:href="#1237" rcr:neighbour="2523"/>
        <gml:directedEdge orientation="+" xlink:href="#2255"/>
        <gml:directedEdge orientation="-" xlink:href="#1228" rcr:neighbour="2522"/>
        <gml:directedEdge orientation="+" xlink:href="#2256"/>
        <gml:directedEdge orientation="-" xlink:href="#2061" rcr:neighbour="2619"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2668">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2257"/>
        <gml:directedEdge orientation="-" xlink:href="#1112" rcr:neighbour="2509"/>
        <gml:directedEdge orientation="+" xlink:href="#2258"/>
        <gml:directedEdge orientation="-" xlink:href="#2071" rcr:neighbour="2621"/>
        <gml:directedEdge orientation="+" xlink:href="#2259"/>
        <gml:directedEdge orientation="-" xlink:href="#1264" rcr:neighbour="2526"/>
        <gml:directedEdge orientation="+" xlink:href="#2260"/>
        <gml:directedEdge orientation="-" xlink:href="#1255" rcr:neighbour="2525"/>
        <gml:directedEdge orientation="+" xlink:href="#2261"/>
        <gml:directedEdge orientation="-" xlink:href="#2065" rcr:neighbour="2620"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2669">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2262"/>
        <gml:directedEdge orientation="-" xlink:href="#1139" rcr:neighbour="2512"/>
        <gml:directedEdge orientation="+" xlink:href="#2263"/>
        <gml:directedEdge orientation="-" xlink:href="#2075" rcr:neighbour="2622"/>
        <gml:directedEdge orientation="+" xlink:href="#2264"/>
        <gml:directedEdge orientation="-" xlink:href="#1291" rcr:neighbour="2529"/>
        <gml:directedEdge orientation="+" xlink:href="#2265"/>
        <gml:directedEdge orientation="-" xlink:href="#1282" rcr:neighbour="2528"/>
        <gml:directedEdge orientation="+" xlink:href="#2266"/>
        <gml:directedEdge orientation="-" xlink:href="#2069" rcr:neighbour="2621"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2670">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2267"/>
        <gml:directedEdge orientation="-" xlink:href="#1166" rcr:neighbour="2515"/>
        <gml:directedEdge orientation="+" xlink:href="#2268"/>
        <gml:directedEdge orientation="-" xlink:href="#2079" rcr:neighbour="2623"/>
        <gml:directedEdge orientation="+" xlink:href="#2269"/>
        <gml:directedEdge orientation="-" xlink:href="#1318" rcr:neighbour="2532"/>
        <gml:directedEdge orientation="+" xlink:href="#2270"/>
        <gml:directedEdge orientation="-" xlink:href="#1309" rcr:neighbour="2531"/>
        <gml:directedEdge orientation="+" xlink:href="#2271"/>
        <gml:directedEdge orientation="-" xlink:href="#2073" rcr:neighbour="2622"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2671">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2272"/>
        <gml:directedEdge orientation="-" xlink:href="#1193" rcr:neighbour="2518"/>
        <gml:directedEdge orientation="+" xlink:href="#2273"/>
        <gml:directedEdge orientation="-" xlink:href="#2083" rcr:neighbour="2624"/>
        <gml:directedEdge orientation="+" xlink:href="#2274"/>
        <gml:directedEdge orientation="-" xlink:href="#1345" rcr:neighbour="2535"/>
        <gml:directedEdge orientation="+" xlink:href="#2275"/>
        <gml:directedEdge orientation="-" xlink:href="#1336" rcr:neighbour="2534"/>
        <gml:directedEdge orientation="+" xlink:href="#2276"/>
        <gml:directedEdge orientation="-" xlink:href="#2077" rcr:neighbour="2623"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2672">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2277"/>
        <gml:directedEdge orientation="-" xlink:href="#1220" rcr:neighbour="2521"/>
        <gml:directedEdge orientation="+" xlink:href="#2278"/>
        <gml:directedEdge orientation="-" xlink:href="#2087" rcr:neighbour="2625"/>
        <gml:directedEdge orientation="+" xlink:href="#2279"/>
        <gml:directedEdge orientation="-" xlink:href="#1372" rcr:neighbour="2538"/>
        <gml:directedEdge orientation="+" xlink:href="#2280"/>
        <gml:directedEdge orientation="-" xlink:href="#1363" rcr:neighbour="2537"/>
        <gml:directedEdge orientation="+" xlink:href="#2281"/>
        <gml:directedEdge orientation="-" xlink:href="#2081" rcr:neighbour="2624"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2673">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2282"/>
        <gml:directedEdge orientation="-" xlink:href="#1247" rcr:neighbour="2524"/>
        <gml:directedEdge orientation="+" xlink:href="#2283"/>
        <gml:directedEdge orientation="-" xlink:href="#2095" rcr:neighbour="2627"/>
        <gml:directedEdge orientation="+" xlink:href="#2284"/>
        <gml:directedEdge orientation="-" xlink:href="#1399" rcr:neighbour="2541"/>
        <gml:directedEdge orientation="+" xlink:href="#2285"/>
        <gml:directedEdge orientation="-" xlink:href="#1390" rcr:neighbour="2540"/>
        <gml:directedEdge orientation="+" xlink:href="#2286"/>
        <gml:directedEdge orientation="-" xlink:href="#2089" rcr:neighbour="2626"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2674">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2287"/>
        <gml:directedEdge orientation="-" xlink:href="#1274" rcr:neighbour="2527"/>
        <gml:directedEdge orientation="+" xlink:href="#2288"/>
        <gml:directedEdge orientation="-" xlink:href="#2099" rcr:neighbour="2628"/>
        <gml:directedEdge orientation="+" xlink:href="#2289"/>
        <gml:directedEdge orientation="-" xlink:href="#1426" rcr:neighbour="2544"/>
        <gml:directedEdge orientation="+" xlink:href="#2290"/>
        <gml:directedEdge orientation="-" xlink:href="#1417" rcr:neighbour="2543"/>
        <gml:directedEdge orientation="+" xlink:href="#2291"/>
        <gml:directedEdge orientation="-" xlink:href="#2093" rcr:neighbour="2627"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2675">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2292"/>
        <gml:directedEdge orientation="-" xlink:href="#1301" rcr:neighbour="2530"/>
        <gml:directedEdge orientation="+" xlink:href="#2293"/>
        <gml:directedEdge orientation="-" xlink:href="#2103" rcr:neighbour="2629"/>
        <gml:directedEdge orientation="+" xlink:href="#2294"/>
        <gml:directedEdge orientation="-" xlink:href="#1453" rcr:neighbour="2547"/>
        <gml:directedEdge orientation="+" xlink:href="#2295"/>
        <gml:directedEdge orientation="-" xlink:href="#1444" rcr:neighbour="2546"/>
        <gml:directedEdge orientation="+" xlink:href="#2296"/>
        <gml:directedEdge orientation="-" xlink:href="#2097" rcr:neighbour="2628"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2676">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2297"/>
        <gml:directedEdge orientation="-" xlink:href="#1328" rcr:neighbour="2533"/>
        <gml:directedEdge orientation="+" xlink:href="#2298"/>
        <gml:directedEdge orientation="-" xlink:href="#2107" rcr:neighbour="2630"/>
        <gml:directedEdge orientation="+" xlink:href="#2299"/>
        <gml:directedEdge orientation="-" xlink:href="#1480" rcr:neighbour="2550"/>
        <gml:directedEdge orientation="+" xlink:href="#2300"/>
        <gml:directedEdge orientation="-" xlink:href="#1471" rcr:neighbour="2549"/>
        <gml:directedEdge orientation="+" xlink:href="#2301"/>
        <gml:directedEdge orientation="-" xlink:href="#2101" rcr:neighbour="2629"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2677">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2302"/>
        <gml:directedEdge orientation="-" xlink:href="#1355" rcr:neighbour="2536"/>
        <gml:directedEdge orientation="+" xlink:href="#2303"/>
        <gml:directedEdge orientation="-" xlink:href="#2111" rcr:neighbour="2631"/>
        <gml:directedEdge orientation="+" xlink:href="#2304"/>
        <gml:directedEdge orientation="-" xlink:href="#1507" rcr:neighbour="2553"/>
        <gml:directedEdge orientation="+" xlink:href="#2305"/>
        <gml:directedEdge orientation="-" xlink:href="#1498" rcr:neighbour="2552"/>
        <gml:directedEdge orientation="+" xlink:href="#2306"/>
        <gml:directedEdge orientation="-" xlink:href="#2105" rcr:neighbour="2630"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2678">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2307"/>
        <gml:directedEdge orientation="-" xlink:href="#1382" rcr:neighbour="2539"/>
        <gml:directedEdge orientation="+" xlink:href="#2308"/>
        <gml:directedEdge orientation="-" xlink:href="#2115" rcr:neighbour="2632"/>
        <gml:directedEdge orientation="+" xlink:href="#2309"/>
        <gml:directedEdge orientation="-" xlink:href="#1534" rcr:neighbour="2556"/>
        <gml:directedEdge orientation="+" xlink:href="#2310"/>
        <gml:directedEdge orientation="-" xlink:href="#1525" rcr:neighbour="2555"/>
        <gml:directedEdge orientation="+" xlink:href="#2311"/>
        <gml:directedEdge orientation="-" xlink:href="#2109" rcr:neighbour="2631"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2679">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2312"/>
        <gml:directedEdge orientation="-" xlink:href="#1409" rcr:neighbour="2542"/>
        <gml:directedEdge orientation="+" xlink:href="#2313"/>
        <gml:directedEdge orientation="-" xlink:href="#2123" rcr:neighbour="2634"/>
        <gml:directedEdge orientation="+" xlink:href="#2314"/>
        <gml:directedEdge orientation="-" xlink:href="#1561" rcr:neighbour="2559"/>
        <gml:directedEdge orientation="+" xlink:href="#2315"/>
        <gml:directedEdge orientation="-" xlink:href="#1552" rcr:neighbour="2558"/>
        <gml:directedEdge orientation="+" xlink:href="#2316"/>
        <gml:directedEdge orientation="-" xlink:href="#2117" rcr:neighbour="2633"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2680">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2317"/>
        <gml:directedEdge orientation="-" xlink:href="#1436" rcr:neighbour="2545"/>
        <gml:directedEdge orientation="+" xlink:href="#2318"/>
        <gml:directedEdge orientation="-" xlink:href="#2127" rcr:neighbour="2635"/>
        <gml:directedEdge orientation="+" xlink:href="#2319"/>
        <gml:directedEdge orientation="-" xlink:href="#1588" rcr:neighbour="2562"/>
        <gml:directedEdge orientation="+" xlink:href="#2320"/>
        <gml:directedEdge orientation="-" xlink:href="#1579" rcr:neighbour="2561"/>
        <gml:directedEdge orientation="+" xlink:href="#2321"/>
        <gml:directedEdge orientation="-" xlink:href="#2121" rcr:neighbour="2634"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2681">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2322"/>
        <gml:directedEdge orientation="-" xlink:href="#1463" rcr:neighbour="2548"/>
        <gml:directedEdge orientation="+" xlink:href="#2323"/>
        <gml:directedEdge orientation="-" xlink:href="#2131" rcr:neighbour="2636"/>
        <gml:directedEdge orientation="+" xlink:href="#2324"/>
        <gml:directedEdge orientation="-" xlink:href="#1615" rcr:neighbour="2565"/>
        <gml:directedEdge orientation="+" xlink:href="#2325"/>
        <gml:directedEdge orientation="-" xlink:href="#1606" rcr:neighbour="2564"/>
        <gml:directedEdge orientation="+" xlink:href="#2326"/>
        <gml:directedEdge orientation="-" xlink:href="#2125" rcr:neighbour="2635"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2682">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2327"/>
        <gml:directedEdge orientation="-" xlink:href="#1490" rcr:neighbour="2551"/>
        <gml:directedEdge orientation="+" xlink:href="#2328"/>
        <gml:directedEdge orientation="-" xlink:href="#2135" rcr:neighbour="2637"/>
        <gml:directedEdge orientation="+" xlink:href="#2329"/>
        <gml:directedEdge orientation="-" xlink:href="#1642" rcr:neighbour="2568"/>
        <gml:directedEdge orientation="+" xlink:href="#2330"/>
        <gml:directedEdge orientation="-" xlink:href="#1633" rcr:neighbour="2567"/>
        <gml:directedEdge orientation="+" xlink:href="#2331"/>
        <gml:directedEdge orientation="-" xlink:href="#2129" rcr:neighbour="2636"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2683">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2332"/>
        <gml:directedEdge orientation="-" xlink:href="#1517" rcr:neighbour="2554"/>
        <gml:directedEdge orientation="+" xlink:href="#2333"/>
        <gml:directedEdge orientation="-" xlink:href="#2139" rcr:neighbour="2638"/>
        <gml:directedEdge orientation="+" xlink:href="#2334"/>
        <gml:directedEdge orientation="-" xlink:href="#1669" rcr:neighbour="2571"/>
        <gml:directedEdge orientation="+" xlink:href="#2335"/>
        <gml:directedEdge orientation="-" xlink:href="#1660" rcr:neighbour="2570"/>
        <gml:directedEdge orientation="+" xlink:href="#2336"/>
        <gml:directedEdge orientation="-" xlink:href="#2133" rcr:neighbour="2637"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2684">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2337"/>
        <gml:directedEdge orientation="-" xlink:href="#1544" rcr:neighbour="2557"/>
        <gml:directedEdge orientation="+" xlink:href="#2338"/>
        <gml:directedEdge orientation="-" xlink:href="#2143" rcr:neighbour="2639"/>
        <gml:directedEdge orientation="+" xlink:href="#2339"/>
        <gml:directedEdge orientation="-" xlink:href="#1696" rcr:neighbour="2574"/>
        <gml:directedEdge orientation="+" xlink:href="#2340"/>
        <gml:directedEdge orientation="-" xlink:href="#1687" rcr:neighbour="2573"/>
        <gml:directedEdge orientation="+" xlink:href="#2341"/>
        <gml:directedEdge orientation="-" xlink:href="#2137" rcr:neighbour="2638"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2685">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2342"/>
        <gml:directedEdge orientation="-" xlink:href="#1571" rcr:neighbour="2560"/>
        <gml:directedEdge orientation="+" xlink:href="#2343"/>
        <gml:directedEdge orientation="-" xlink:href="#2151" rcr:neighbour="2641"/>
        <gml:directedEdge orientation="+" xlink:href="#2344"/>
        <gml:directedEdge orientation="-" xlink:href="#1723" rcr:neighbour="2577"/>
        <gml:directedEdge orientation="+" xlink:href="#2345"/>
        <gml:directedEdge orientation="-" xlink:href="#1714" rcr:neighbour="2576"/>
        <gml:directedEdge orientation="+" xlink:href="#2346"/>
        <gml:directedEdge orientation="-" xlink:href="#2145" rcr:neighbour="2640"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2686">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2347"/>
        <gml:directedEdge orientation="-" xlink:href="#1598" rcr:neighbour="2563"/>
        <gml:directedEdge orientation="+" xlink:href="#2348"/>
        <gml:directedEdge orientation="-" xlink:href="#2155" rcr:neighbour="2642"/>
        <gml:directedEdge orientation="+" xlink:href="#2349"/>
        <gml:directedEdge orientation="-" xlink:href="#1750" rcr:neighbour="2580"/>
        <gml:directedEdge orientation="+" xlink:href="#2350"/>
        <gml:directedEdge orientation="-" xlink:href="#1741" rcr:neighbour="2579"/>
        <gml:directedEdge orientation="+" xlink:href="#2351"/>
        <gml:directedEdge orientation="-" xlink:href="#2149" rcr:neighbour="2641"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2687">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2352"/>
        <gml:directedEdge orientation="-" xlink:href="#1625" rcr:neighbour="2566"/>
        <gml:directedEdge orientation="+" xlink:href="#2353"/>
        <gml:directedEdge orientation="-" xlink:href="#2159" rcr:neighbour="2643"/>
        <gml:directedEdge orientation="+" xlink:href="#2354"/>
        <gml:directedEdge orientation="-" xlink:href="#1777" rcr:neighbour="2583"/>
        <gml:directedEdge orientation="+" xlink:href="#2355"/>
        <gml:directedEdge orientation="-" xlink:href="#1768" rcr:neighbour="2582"/>
        <gml:directedEdge orientation="+" xlink:href="#2356"/>
        <gml:directedEdge orientation="-" xlink:href="#2153" rcr:neighbour="2642"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2688">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2357"/>
        <gml:directedEdge orientation="-" xlink:href="#1652" rcr:neighbour="2569"/>
        <gml:directedEdge orientation="+" xlink:href="#2358"/>
        <gml:directedEdge orientation="-" xlink:href="#2163" rcr:neighbour="2644"/>
        <gml:directedEdge orientation="+" xlink:href="#2359"/>
        <gml:directedEdge orientation="-" xlink:href="#1804" rcr:neighbour="2586"/>
        <gml:directedEdge orientation="+" xlink:href="#2360"/>
        <gml:directedEdge orientation="-" xlink:href="#1795" rcr:neighbour="2585"/>
        <gml:directedEdge orientation="+" xlink:href="#2361"/>
        <gml:directedEdge orientation="-" xlink:href="#2157" rcr:neighbour="2643"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2689">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2362"/>
        <gml:directedEdge orientation="-" xlink:href="#1679" rcr:neighbour="2572"/>
        <gml:directedEdge orientation="+" xlink:href="#2363"/>
        <gml:directedEdge orientation="-" xlink:href="#2167" rcr:neighbour="2645"/>
        <gml:directedEdge orientation="+" xlink:href="#2364"/>
        <gml:directedEdge orientation="-" xlink:href="#1831" rcr:neighbour="2589"/>
        <gml:directedEdge orientation="+" xlink:href="#2365"/>
        <gml:directedEdge orientation="-" xlink:href="#1822" rcr:neighbour="2588"/>
        <gml:directedEdge orientation="+" xlink:href="#2366"/>
        <gml:directedEdge orientation="-" xlink:href="#2161" rcr:neighbour="2644"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2690">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2367"/>
        <gml:directedEdge orientation="-" xlink:href="#1706" rcr:neighbour="2575"/>
        <gml:directedEdge orientation="+" xlink:href="#2368"/>
        <gml:directedEdge orientation="-" xlink:href="#2171" rcr:neighbour="2646"/>
        <gml:directedEdge orientation="+" xlink:href="#2369"/>
        <gml:directedEdge orientation="-" xlink:href="#1858" rcr:neighbour="2592"/>
        <gml:directedEdge orientation="+" xlink:href="#2370"/>
        <gml:directedEdge orientation="-" xlink:href="#1849" rcr:neighbour="2591"/>
        <gml:directedEdge orientation="+" xlink:href="#2371"/>
        <gml:directedEdge orientation="-" xlink:href="#2165" rcr:neighbour="2645"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2691">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2372"/>
        <gml:directedEdge orientation="-" xlink:href="#1733" rcr:neighbour="2578"/>
        <gml:directedEdge orientation="+" xlink:href="#2373"/>
        <gml:directedEdge orientation="-" xlink:href="#2179" rcr:neighbour="2648"/>
        <gml:directedEdge orientation="+" xlink:href="#2374"/>
        <gml:directedEdge orientation="-" xlink:href="#1885" rcr:neighbour="2595"/>
        <gml:directedEdge orientation="+" xlink:href="#2375"/>
        <gml:directedEdge orientation="-" xlink:href="#1876" rcr:neighbour="2594"/>
        <gml:directedEdge orientation="+" xlink:href="#2376"/>
        <gml:directedEdge orientation="-" xlink:href="#2173" rcr:neighbour="2647"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2692">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2377"/>
        <gml:directedEdge orientation="-" xlink:href="#1760" rcr:neighbour="2581"/>
        <gml:directedEdge orientation="+" xlink:href="#2378"/>
        <gml:directedEdge orientation="-" xlink:href="#2183" rcr:neighbour="2649"/>
        <gml:directedEdge orientation="+" xlink:href="#2379"/>
        <gml:directedEdge orientation="-" xlink:href="#1912" rcr:neighbour="2598"/>
        <gml:directedEdge orientation="+" xlink:href="#2380"/>
        <gml:directedEdge orientation="-" xlink:href="#1903" rcr:neighbour="2597"/>
        <gml:directedEdge orientation="+" xlink:href="#2381"/>
        <gml:directedEdge orientation="-" xlink:href="#2177" rcr:neighbour="2648"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2693">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2382"/>
        <gml:directedEdge orientation="-" xlink:href="#1787" rcr:neighbour="2584"/>
        <gml:directedEdge orientation="+" xlink:href="#2383"/>
        <gml:directedEdge orientation="-" xlink:href="#2187" rcr:neighbour="2650"/>
        <gml:directedEdge orientation="+" xlink:href="#2384"/>
        <gml:directedEdge orientation="-" xlink:href="#1939" rcr:neighbour="2601"/>
        <gml:directedEdge orientation="+" xlink:href="#2385"/>
        <gml:directedEdge orientation="-" xlink:href="#1930" rcr:neighbour="2600"/>
        <gml:directedEdge orientation="+" xlink:href="#2386"/>
        <gml:directedEdge orientation="-" xlink:href="#2181" rcr:neighbour="2649"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2694">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2387"/>
        <gml:directedEdge orientation="-" xlink:href="#1814" rcr:neighbour="2587"/>
        <gml:directedEdge orientation="+" xlink:href="#2388"/>
        <gml:directedEdge orientation="-" xlink:href="#2191" rcr:neighbour="2651"/>
        <gml:directedEdge orientation="+" xlink:href="#2389"/>
        <gml:directedEdge orientation="-" xlink:href="#1966" rcr:neighbour="2604"/>
        <gml:directedEdge orientation="+" xlink:href="#2390"/>
        <gml:directedEdge orientation="-" xlink:href="#1957" rcr:neighbour="2603"/>
        <gml:directedEdge orientation="+" xlink:href="#2391"/>
        <gml:directedEdge orientation="-" xlink:href="#2185" rcr:neighbour="2650"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2695">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2392"/>
        <gml:directedEdge orientation="-" xlink:href="#1841" rcr:neighbour="2590"/>
        <gml:directedEdge orientation="+" xlink:href="#2393"/>
        <gml:directedEdge orientation="-" xlink:href="#2195" rcr:neighbour="2652"/>
        <gml:directedEdge orientation="+" xlink:href="#2394"/>
        <gml:directedEdge orientation="-" xlink:href="#1993" rcr:neighbour="2607"/>
        <gml:directedEdge orientation="+" xlink:href="#2395"/>
        <gml:directedEdge orientation="-" xlink:href="#1984" rcr:neighbour="2606"/>
        <gml:directedEdge orientation="+" xlink:href="#2396"/>
        <gml:directedEdge orientation="-" xlink:href="#2189" rcr:neighbour="2651"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2696">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2397"/>
        <gml:directedEdge orientation="-" xlink:href="#1868" rcr:neighbour="2593"/>
        <gml:directedEdge orientation="+" xlink:href="#2398"/>
        <gml:directedEdge orientation="-" xlink:href="#2199" rcr:neighbour="2653"/>
        <gml:directedEdge orientation="+" xlink:href="#2399"/>
        <gml:directedEdge orientation="-" xlink:href="#2020" rcr:neighbour="2610"/>
        <gml:directedEdge orientation="+" xlink:href="#2400"/>
        <gml:directedEdge orientation="-" xlink:href="#2011" rcr:neighbour="2609"/>
        <gml:directedEdge orientation="+" xlink:href="#2401"/>
        <gml:directedEdge orientation="-" xlink:href="#2193" rcr:neighbour="2652"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2697">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2402"/>
        <gml:directedEdge orientation="-" xlink:href="#1895" rcr:neighbour="2596"/>
        <gml:directedEdge orientation="+" xlink:href="#2403"/>
        <gml:directedEdge orientation="-" xlink:href="#2207" rcr:neighbour="2655"/>
        <gml:directedEdge orientation="+" xlink:href="#2404"/>
        <gml:directedEdge orientation="-" xlink:href="#2201" rcr:neighbour="2654"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2698">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2405"/>
        <gml:directedEdge orientation="-" xlink:href="#1922" rcr:neighbour="2599"/>
        <gml:directedEdge orientation="+" xlink:href="#2406"/>
        <gml:directedEdge orientation="-" xlink:href="#2211" rcr:neighbour="2656"/>
        <gml:directedEdge orientation="+" xlink:href="#2407"/>
        <gml:directedEdge orientation="-" xlink:href="#2205" rcr:neighbour="2655"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2699">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2408"/>
        <gml:directedEdge orientation="-" xlink:href="#1949" rcr:neighbour="2602"/>
        <gml:directedEdge orientation="+" xlink:href="#2409"/>
        <gml:directedEdge orientation="-" xlink:href="#2215" rcr:neighbour="2657"/>
        <gml:directedEdge orientation="+" xlink:href="#2410"/>
        <gml:directedEdge orientation="-" xlink:href="#2209" rcr:neighbour="2656"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2700">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2411"/>
        <gml:directedEdge orientation="-" xlink:href="#1976" rcr:neighbour="2605"/>
        <gml:directedEdge orientation="+" xlink:href="#2412"/>
        <gml:directedEdge orientation="-" xlink:href="#2219" rcr:neighbour="2658"/>
        <gml:directedEdge orientation="+" xlink:href="#2413"/>
        <gml:directedEdge orientation="-" xlink:href="#2213" rcr:neighbour="2657"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2701">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2414"/>
        <gml:directedEdge orientation="-" xlink:href="#2003" rcr:neighbour="2608"/>
        <gml:directedEdge orientation="+" xlink:href="#2415"/>
        <gml:directedEdge orientation="-" xlink:href="#2223" rcr:neighbour="2659"/>
        <gml:directedEdge orientation="+" xlink:href="#2416"/>
        <gml:directedEdge orientation="-" xlink:href="#2217" rcr:neighbour="2658"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2702">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#2417"/>
        <gml:directedEdge orientation="-" xlink:href="#2030" rcr:neighbour="2611"/>
        <gml:directedEdge orientation="+" xlink:href="#2418"/>
        <gml:directedEdge orientation="-" xlink:href="#2227" rcr:neighbour="2660"/>
        <gml:directedEdge orientation="+" xlink:href="#2419"/>
        <gml:directedEdge orientation="-" xlink:href="#2221" rcr:neighbour="2659"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2703">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2034" rcr:neighbour="2612"/>
        <gml:directedEdge orientation="+" xlink:href="#2420"/>
        <gml:directedEdge orientation="-" xlink:href="#2060" rcr:neighbour="2619"/>
        <gml:directedEdge orientation="+" xlink:href="#2421"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2704">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2038" rcr:neighbour="2613"/>
        <gml:directedEdge orientation="+" xlink:href="#2422"/>
        <gml:directedEdge orientation="-" xlink:href="#2064" rcr:neighbour="2620"/>
        <gml:directedEdge orientation="+" xlink:href="#2423"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2705">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2042" rcr:neighbour="2614"/>
        <gml:directedEdge orientation="+" xlink:href="#2424"/>
        <gml:directedEdge orientation="-" xlink:href="#2068" rcr:neighbour="2621"/>
        <gml:directedEdge orientation="+" xlink:href="#2425"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2706">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2046" rcr:neighbour="2615"/>
        <gml:directedEdge orientation="+" xlink:href="#2426"/>
        <gml:directedEdge orientation="-" xlink:href="#2072" rcr:neighbour="2622"/>
        <gml:directedEdge orientation="+" xlink:href="#2427"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2707">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2050" rcr:neighbour="2616"/>
        <gml:directedEdge orientation="+" xlink:href="#2428"/>
        <gml:directedEdge orientation="-" xlink:href="#2076" rcr:neighbour="2623"/>
        <gml:directedEdge orientation="+" xlink:href="#2429"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2708">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2054" rcr:neighbour="2617"/>
        <gml:directedEdge orientation="+" xlink:href="#2430"/>
        <gml:directedEdge orientation="-" xlink:href="#2080" rcr:neighbour="2624"/>
        <gml:directedEdge orientation="+" xlink:href="#2431"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2709">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2058" rcr:neighbour="2618"/>
        <gml:directedEdge orientation="+" xlink:href="#2432"/>
        <gml:directedEdge orientation="-" xlink:href="#2084" rcr:neighbour="2625"/>
        <gml:directedEdge orientation="+" xlink:href="#2433"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2710">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2062" rcr:neighbour="2619"/>
        <gml:directedEdge orientation="+" xlink:href="#2434"/>
        <gml:directedEdge orientation="-" xlink:href="#2088" rcr:neighbour="2626"/>
        <gml:directedEdge orientation="+" xlink:href="#2435"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2711">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2066" rcr:neighbour="2620"/>
        <gml:directedEdge orientation="+" xlink:href="#2436"/>
        <gml:directedEdge orientation="-" xlink:href="#2092" rcr:neighbour="2627"/>
        <gml:directedEdge orientation="+" xlink:href="#2437"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2712">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2070" rcr:neighbour="2621"/>
        <gml:directedEdge orientation="+" xlink:href="#2438"/>
        <gml:directedEdge orientation="-" xlink:href="#2096" rcr:neighbour="2628"/>
        <gml:directedEdge orientation="+" xlink:href="#2439"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2713">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2074" rcr:neighbour="2622"/>
        <gml:directedEdge orientation="+" xlink:href="#2440"/>
        <gml:directedEdge orientation="-" xlink:href="#2100" rcr:neighbour="2629"/>
        <gml:directedEdge orientation="+" xlink:href="#2441"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2714">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2078" rcr:neighbour="2623"/>
        <gml:directedEdge orientation="+" xlink:href="#2442"/>
        <gml:directedEdge orientation="-" xlink:href="#2104" rcr:neighbour="2630"/>
        <gml:directedEdge orientation="+" xlink:href="#2443"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2715">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2082" rcr:neighbour="2624"/>
        <gml:directedEdge orientation="+" xlink:href="#2444"/>
        <gml:directedEdge orientation="-" xlink:href="#2108" rcr:neighbour="2631"/>
        <gml:directedEdge orientation="+" xlink:href="#2445"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2716">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2086" rcr:neighbour="2625"/>
        <gml:directedEdge orientation="+" xlink:href="#2446"/>
        <gml:directedEdge orientation="-" xlink:href="#2112" rcr:neighbour="2632"/>
        <gml:directedEdge orientation="+" xlink:href="#2447"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2717">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2090" rcr:neighbour="2626"/>
        <gml:directedEdge orientation="+" xlink:href="#2448"/>
        <gml:directedEdge orientation="-" xlink:href="#2116" rcr:neighbour="2633"/>
        <gml:directedEdge orientation="+" xlink:href="#2449"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2718">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2094" rcr:neighbour="2627"/>
        <gml:directedEdge orientation="+" xlink:href="#2450"/>
        <gml:directedEdge orientation="-" xlink:href="#2120" rcr:neighbour="2634"/>
        <gml:directedEdge orientation="+" xlink:href="#2451"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2719">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2098" rcr:neighbour="2628"/>
        <gml:directedEdge orientation="+" xlink:href="#2452"/>
        <gml:directedEdge orientation="-" xlink:href="#2124" rcr:neighbour="2635"/>
        <gml:directedEdge orientation="+" xlink:href="#2453"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2720">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2102" rcr:neighbour="2629"/>
        <gml:directedEdge orientation="+" xlink:href="#2454"/>
        <gml:directedEdge orientation="-" xlink:href="#2128" rcr:neighbour="2636"/>
        <gml:directedEdge orientation="+" xlink:href="#2455"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2721">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2106" rcr:neighbour="2630"/>
        <gml:directedEdge orientation="+" xlink:href="#2456"/>
        <gml:directedEdge orientation="-" xlink:href="#2132" rcr:neighbour="2637"/>
        <gml:directedEdge orientation="+" xlink:href="#2457"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2722">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2110" rcr:neighbour="2631"/>
        <gml:directedEdge orientation="+" xlink:href="#2458"/>
        <gml:directedEdge orientation="-" xlink:href="#2136" rcr:neighbour="2638"/>
        <gml:directedEdge orientation="+" xlink:href="#2459"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2723">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2114" rcr:neighbour="2632"/>
        <gml:directedEdge orientation="+" xlink:href="#2460"/>
        <gml:directedEdge orientation="-" xlink:href="#2140" rcr:neighbour="2639"/>
        <gml:directedEdge orientation="+" xlink:href="#2461"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2724">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2118" rcr:neighbour="2633"/>
        <gml:directedEdge orientation="+" xlink:href="#2462"/>
        <gml:directedEdge orientation="-" xlink:href="#2144" rcr:neighbour="2640"/>
        <gml:directedEdge orientation="+" xlink:href="#2463"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2725">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2122" rcr:neighbour="2634"/>
        <gml:directedEdge orientation="+" xlink:href="#2464"/>
        <gml:directedEdge orientation="-" xlink:href="#2148" rcr:neighbour="2641"/>
        <gml:directedEdge orientation="+" xlink:href="#2465"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2726">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2126" rcr:neighbour="2635"/>
        <gml:directedEdge orientation="+" xlink:href="#2466"/>
        <gml:directedEdge orientation="-" xlink:href="#2152" rcr:neighbour="2642"/>
        <gml:directedEdge orientation="+" xlink:href="#2467"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2727">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2130" rcr:neighbour="2636"/>
        <gml:directedEdge orientation="+" xlink:href="#2468"/>
        <gml:directedEdge orientation="-" xlink:href="#2156" rcr:neighbour="2643"/>
        <gml:directedEdge orientation="+" xlink:href="#2469"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2728">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2134" rcr:neighbour="2637"/>
        <gml:directedEdge orientation="+" xlink:href="#2470"/>
        <gml:directedEdge orientation="-" xlink:href="#2160" rcr:neighbour="2644"/>
        <gml:directedEdge orientation="+" xlink:href="#2471"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2729">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2138" rcr:neighbour="2638"/>
        <gml:directedEdge orientation="+" xlink:href="#2472"/>
        <gml:directedEdge orientation="-" xlink:href="#2164" rcr:neighbour="2645"/>
        <gml:directedEdge orientation="+" xlink:href="#2473"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2730">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2142" rcr:neighbour="2639"/>
        <gml:directedEdge orientation="+" xlink:href="#2474"/>
        <gml:directedEdge orientation="-" xlink:href="#2168" rcr:neighbour="2646"/>
        <gml:directedEdge orientation="+" xlink:href="#2475"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2731">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2146" rcr:neighbour="2640"/>
        <gml:directedEdge orientation="+" xlink:href="#2476"/>
        <gml:directedEdge orientation="-" xlink:href="#2172" rcr:neighbour="2647"/>
        <gml:directedEdge orientation="+" xlink:href="#2477"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2732">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2150" rcr:neighbour="2641"/>
        <gml:directedEdge orientation="+" xlink:href="#2478"/>
        <gml:directedEdge orientation="-" xlink:href="#2176" rcr:neighbour="2648"/>
        <gml:directedEdge orientation="+" xlink:href="#2479"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2733">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2154" rcr:neighbour="2642"/>
        <gml:directedEdge orientation="+" xlink:href="#2480"/>
        <gml:directedEdge orientation="-" xlink:href="#2180" rcr:neighbour="2649"/>
        <gml:directedEdge orientation="+" xlink:href="#2481"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2734">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2158" rcr:neighbour="2643"/>
        <gml:directedEdge orientation="+" xlink:href="#2482"/>
        <gml:directedEdge orientation="-" xlink:href="#2184" rcr:neighbour="2650"/>
        <gml:directedEdge orientation="+" xlink:href="#2483"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2735">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2162" rcr:neighbour="2644"/>
        <gml:directedEdge orientation="+" xlink:href="#2484"/>
        <gml:directedEdge orientation="-" xlink:href="#2188" rcr:neighbour="2651"/>
        <gml:directedEdge orientation="+" xlink:href="#2485"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2736">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2166" rcr:neighbour="2645"/>
        <gml:directedEdge orientation="+" xlink:href="#2486"/>
        <gml:directedEdge orientation="-" xlink:href="#2192" rcr:neighbour="2652"/>
        <gml:directedEdge orientation="+" xlink:href="#2487"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2737">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2170" rcr:neighbour="2646"/>
        <gml:directedEdge orientation="+" xlink:href="#2488"/>
        <gml:directedEdge orientation="-" xlink:href="#2196" rcr:neighbour="2653"/>
        <gml:directedEdge orientation="+" xlink:href="#2489"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2738">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2174" rcr:neighbour="2647"/>
        <gml:directedEdge orientation="+" xlink:href="#2490"/>
        <gml:directedEdge orientation="-" xlink:href="#2200" rcr:neighbour="2654"/>
        <gml:directedEdge orientation="+" xlink:href="#2491"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2739">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2178" rcr:neighbour="2648"/>
        <gml:directedEdge orientation="+" xlink:href="#2492"/>
        <gml:directedEdge orientation="-" xlink:href="#2204" rcr:neighbour="2655"/>
        <gml:directedEdge orientation="+" xlink:href="#2493"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2740">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2182" rcr:neighbour="2649"/>
        <gml:directedEdge orientation="+" xlink:href="#2494"/>
        <gml:directedEdge orientation="-" xlink:href="#2208" rcr:neighbour="2656"/>
        <gml:directedEdge orientation="+" xlink:href="#2495"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2741">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2186" rcr:neighbour="2650"/>
        <gml:directedEdge orientation="+" xlink:href="#2496"/>
        <gml:directedEdge orientation="-" xlink:href="#2212" rcr:neighbour="2657"/>
        <gml:directedEdge orientation="+" xlink:href="#2497"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2742">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2190" rcr:neighbour="2651"/>
        <gml:directedEdge orientation="+" xlink:href="#2498"/>
        <gml:directedEdge orientation="-" xlink:href="#2216" rcr:neighbour="2658"/>
        <gml:directedEdge orientation="+" xlink:href="#2499"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2743">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2194" rcr:neighbour="2652"/>
        <gml:directedEdge orientation="+" xlink:href="#2500"/>
        <gml:directedEdge orientation="-" xlink:href="#2220" rcr:neighbour="2659"/>
        <gml:directedEdge orientation="+" xlink:href="#2501"/>
      </gml:Face>
    </rcr:road>
    <rcr:road gml:id="2744">
      <gml:Face>
        <gml:directedEdge orientation="-" xlink:href="#2198" rcr:neighbour="2653"/>
        <gml:directedEdge orientation="+" xlink:href="#2502"/>
        <gml:directedEdge orientation="-" xlink:href="#2224" rcr:neighbour="2660"/>
        <gml:directedEdge orientation="+" xlink:href="#2503"/>
      </gml:Face>
    </rcr:road>
  </rcr:roadlist>
  <rcr:spacelist/>
</rcr:map>
